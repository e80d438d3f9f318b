// The two-call enumeration idiom against a fake Vulkan function whose list
// changes between the calls, as layers and devices can.
#include "vk_check.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

using engine::detail::vk_enumerate;

namespace {

// A list the fake reports through the Vulkan convention: null items -> count;
// too small a count -> the first `count` items and VK_INCOMPLETE.
struct FakeList {
  std::vector<std::vector<int>> answers;  // the list as it stands at each call
  int calls = 0;
  VkResult operator()(uint32_t* count, int* items) {
    const std::vector<int>& now = answers[std::min<std::size_t>(calls++, answers.size() - 1)];
    if (!items) {
      *count = static_cast<uint32_t>(now.size());
      return VK_SUCCESS;
    }
    const uint32_t n = std::min<uint32_t>(*count, static_cast<uint32_t>(now.size()));
    for (uint32_t i = 0; i < n; ++i) items[i] = now[i];
    *count = n;
    return n < now.size() ? VK_INCOMPLETE : VK_SUCCESS;
  }
};

TEST(VkEnumerate, AListThatGrewBetweenTheCallsIsAskedForAgain) {
  FakeList fake{{{1, 2}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}}};
  const std::vector<int> items = vk_enumerate<int>("fake", [&](uint32_t* n, int* out) { return fake(n, out); });
  EXPECT_EQ(items, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(fake.calls, 4);
}

TEST(VkEnumerate, AListThatShrankIsCutToWhatWasWritten) {
  FakeList fake{{{1, 2, 3}, {7}}};
  EXPECT_EQ(vk_enumerate<int>("fake", [&](uint32_t* n, int* out) { return fake(n, out); }), (std::vector<int>{7}));
}

TEST(VkEnumerate, AnErrorThrowsNamingTheCall) {
  auto failing = [](uint32_t* n, int*) {
    *n = 0;
    return VK_ERROR_OUT_OF_HOST_MEMORY;
  };
  try {
    (void)vk_enumerate<int>("vkEnumerateSomething", failing);
    ADD_FAILURE() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("vkEnumerateSomething"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("OUT_OF_HOST_MEMORY"), std::string::npos) << e.what();
  }
}

TEST(VkEnumerate, AListThatNeverSettlesIsAnErrorNotALoop) {
  int calls = 0;
  auto growing = [&](uint32_t* n, int* items) {
    const uint32_t size = static_cast<uint32_t>(++calls);  // one more item every call
    if (!items) {
      *n = size;
      return VK_SUCCESS;
    }
    return *n < size ? VK_INCOMPLETE : VK_SUCCESS;
  };
  EXPECT_THROW((void)vk_enumerate<int>("growing", growing), std::runtime_error);
  EXPECT_LE(calls, 32);
}

}  // namespace
