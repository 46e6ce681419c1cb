#include "graph/frame_timer.h"

namespace dof {

int FrameTimer::mark() {
  Mark m;
  if (gpu_) {
    GLuint q = 0;
    glCreateQueries(GL_TIMESTAMP, 1, &q);
    glQueryCounter(q, GL_TIMESTAMP);
    m.query = GlQuery(q);
  } else {
    glFinish();
    m.cpu = std::chrono::steady_clock::now();
  }
  marks_.push_back(std::move(m));
  return static_cast<int>(marks_.size()) - 1;
}

int FrameTimer::begin(const std::string& pass, const std::string& stage) {
  entries_.push_back({{pass, stage, 0.0}, mark(), -1});
  return static_cast<int>(entries_.size()) - 1;
}

void FrameTimer::end(int entry) {
  entries_.at(static_cast<size_t>(entry)).end = mark();
}

double FrameTimer::seconds(const Mark& from, const Mark& to) const {
  if (!gpu_) return std::chrono::duration<double>(to.cpu - from.cpu).count();
  GLuint64 a = 0, b = 0;
  glGetQueryObjectui64v(from.query.id(), GL_QUERY_RESULT, &a);
  glGetQueryObjectui64v(to.query.id(), GL_QUERY_RESULT, &b);
  return static_cast<double>(b - a) * 1e-9;
}

std::vector<PassTiming> FrameTimer::finish() {
  std::vector<PassTiming> timings;
  for (auto& e : entries_) {
    if (e.end < 0) e.end = mark();
    e.timing.milliseconds = 1e3 * seconds(marks_[size_t(e.begin)], marks_[size_t(e.end)]);
    timings.push_back(e.timing);
  }
  entries_.clear();
  marks_.clear();
  return timings;
}

}  // namespace dof
