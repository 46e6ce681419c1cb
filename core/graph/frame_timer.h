#pragma once
// Times the passes of one run and the stages inside them. On llvmpipe GL_TIME_ELAPSED
// under-reports, so a mark there is a glFinish and the CPU clock; on a hardware GL it is a
// GL_TIMESTAMP query, read when the run is over, so the GPU is never stalled in between.
#include <chrono>
#include <string>
#include <vector>

#include "gl/gl.h"

namespace dof {

struct PassTiming {
  std::string pass;
  std::string stage;  // empty: the whole pass
  double milliseconds = 0.0;
  std::string name() const { return stage.empty() ? pass : pass + "/" + stage; }
};

class FrameTimer {
 public:
  explicit FrameTimer(bool gpuQueries) : gpu_(gpuQueries) {}
  // Starts timing `pass` (its `stage` where given); returns the entry to end.
  int begin(const std::string& pass, const std::string& stage = "");
  void end(int entry);
  // The entries in the order they began, in milliseconds.
  std::vector<PassTiming> finish();

 private:
  struct Mark {
    std::chrono::steady_clock::time_point cpu;
    GlQuery query;
  };
  struct Entry {
    PassTiming timing;
    int begin = -1;
    int end = -1;
  };
  int mark();
  double seconds(const Mark& from, const Mark& to) const;

  bool gpu_;
  std::vector<Mark> marks_;
  std::vector<Entry> entries_;
};

}  // namespace dof
