#include "gl_environment.h"

#include <gtest/gtest.h>

#include <memory>

namespace dof::test {
namespace {
std::unique_ptr<GlContext>& slot() {
  static std::unique_ptr<GlContext> context;
  return context;
}
}  // namespace

GlContext& gl() {
  if (!slot()) slot() = createHeadlessContext(false);
  return *slot();
}

}  // namespace dof::test
