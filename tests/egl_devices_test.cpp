// Which EGL device a headless context takes: a GPU's before a software one, or the one named.
#include <gtest/gtest.h>

#include <cstdlib>

#include "gl/egl_devices.h"
#include "input_error.h"

namespace dof::test {
namespace {

EglDeviceInfo device(int index, bool software) {
  EglDeviceInfo d;
  d.index = index;
  d.software = software;
  return d;
}

TEST(EglDevices, AGpuIsTriedBeforeSoftware) {
  // Mesa lists llvmpipe first on a machine with an NVIDIA driver too: it must come last.
  EXPECT_EQ(
      preferredDeviceOrder({device(0, true), device(1, false), device(2, true), device(3, false)}),
      (std::vector<int>{1, 3, 0, 2}));
  EXPECT_EQ(preferredDeviceOrder({device(0, true)}), (std::vector<int>{0}));
  EXPECT_TRUE(preferredDeviceOrder({}).empty());
}

TEST(EglDevices, TheEnvironmentNamesADeviceOrSaysWhatIsWrong) {
  setenv("DOFGRAPH_EGL_DEVICE", "2", 1);
  EXPECT_EQ(deviceFromEnvironment(), 2);
  setenv("DOFGRAPH_EGL_DEVICE", "", 1);
  EXPECT_EQ(deviceFromEnvironment(), std::nullopt);
  setenv("DOFGRAPH_EGL_DEVICE", "gpu", 1);
  EXPECT_NE(inputErrorOf([] { deviceFromEnvironment(); }).find("DOFGRAPH_EGL_DEVICE=gpu"),
            std::string::npos);
  unsetenv("DOFGRAPH_EGL_DEVICE");
  EXPECT_EQ(deviceFromEnvironment(), std::nullopt);
}

}  // namespace
}  // namespace dof::test
