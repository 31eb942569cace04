// The Device leaves the process's malloc settings alone unless its description asks for the CPU
// device tuning. This executable defines mallopt itself, so the Device's calls (libskitter_render
// is linked statically) come here and are counted instead of changing glibc's settings.

#include <gtest/gtest.h>

#include <vector>

#include "skitter/render/device.hpp"

namespace {

struct MalloptCall {
  int param;
  int value;
};
std::vector<MalloptCall>* calls = new std::vector<MalloptCall>;

}  // namespace

extern "C" int mallopt(int param, int value) {
  calls->push_back({param, value});
  return 1;
}

namespace skitter::render {
namespace {

TEST(DeviceMalloc, ByDefaultTheDeviceDoesNotTouchMalloc) {
  calls->clear();
  { Device device; }
  EXPECT_TRUE(calls->empty());
}

TEST(DeviceMalloc, TheOptInTunesMallocOnACpuDeviceOnly) {
  calls->clear();
  std::string type;
  {
    Device device({.tune_malloc_for_cpu_device = true});
    type = device.info().type;
  }
#ifdef __GLIBC__
  if (type == "cpu") {
    // M_MMAP_THRESHOLD 32 MB, M_TRIM_THRESHOLD 256 MB (malloc.h: -3 and -1).
    ASSERT_EQ(calls->size(), 2u);
    EXPECT_EQ((*calls)[0].param, -3);
    EXPECT_EQ((*calls)[0].value, 32 << 20);
    EXPECT_EQ((*calls)[1].param, -1);
    EXPECT_EQ((*calls)[1].value, 256 << 20);
  } else {
    EXPECT_TRUE(calls->empty()) << type;
  }
#else
  EXPECT_TRUE(calls->empty());
#endif
}

}  // namespace
}  // namespace skitter::render
