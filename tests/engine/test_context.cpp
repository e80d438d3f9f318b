// Instance/device set-up, device choice by name, validation bookkeeping.
#include "engine_test_support.hpp"

#include <optional>

using namespace engine;

namespace {

class ContextTest : public enginetest::EngineTest {};

TEST_F(ContextTest, SharedContextHasADeviceAndValidation) {
  const Context& ctx = context();
  EXPECT_NE(ctx.device(), VK_NULL_HANDLE);
  EXPECT_FALSE(ctx.device_info().name.empty());
  EXPECT_TRUE(ctx.validation_enabled());
  EXPECT_EQ(ctx.validation_message_count(), 0u) << (ctx.validation_messages().empty() ? "" : ctx.validation_messages()[0]);
}

TEST_F(ContextTest, DeviceIsChosenByCaseInsensitiveNameSubstring) {
  const std::vector<std::string> names = Context::available_device_names();
  ASSERT_FALSE(names.empty());
  // A middle part of the last device's name, upper-cased, must select exactly that device.
  const std::string& name = names.back();
  std::string part = name.substr(name.size() / 4, std::max<std::size_t>(3, name.size() / 2));
  for (char& c : part) c = char(std::toupper(static_cast<unsigned char>(c)));
  Context ctx(enginetest::validated({.device_name = part}));
  EXPECT_EQ(ctx.device_info().name, name);
}

TEST_F(ContextTest, UnknownDeviceNameListsTheAvailableDevices) {
  try {
    Context ctx(enginetest::validated({.device_name = "no-such-gpu-xyz"}));
    ADD_FAILURE() << "expected an exception";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("no-such-gpu-xyz"), std::string::npos) << message;
    for (const std::string& name : Context::available_device_names())
      EXPECT_NE(message.find(name), std::string::npos) << message;
  }
}

TEST_F(ContextTest, ValidationMessagesAreCountedAndCleared) {
  // Provoke exactly one real validation error on a private context, so the shared one stays clean.
  std::vector<std::string> seen;
  ContextCreateInfo info;
  info.enable_validation = true;
  info.on_validation_message = [&](const std::string& m) { seen.push_back(m); };
  Context ctx(info);
  EXPECT_EQ(ctx.validation_message_count(), 0u);
  VkBufferCreateInfo bad{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bad.size = 0;  // invalid: size must be greater than 0
  bad.usage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
  VkBuffer buffer = VK_NULL_HANDLE;
  if (vkCreateBuffer(ctx.device(), &bad, nullptr, &buffer) == VK_SUCCESS) vkDestroyBuffer(ctx.device(), buffer, nullptr);
  EXPECT_GE(ctx.validation_message_count(), 1u);
  EXPECT_EQ(seen.size(), ctx.validation_message_count());
  EXPECT_NE(ctx.validation_messages().front().find("size"), std::string::npos) << ctx.validation_messages().front();
  ctx.clear_validation_messages();
  EXPECT_EQ(ctx.validation_message_count(), 0u);
}

TEST_F(ContextTest, ContextWithoutValidationRecordsNothing) {
  Context ctx({.enable_validation = false});
  EXPECT_FALSE(ctx.validation_enabled());
  EXPECT_EQ(ctx.validation_message_count(), 0u);
}

}  // namespace

namespace {

/// Points the Vulkan loader at no driver for the lifetime of the object.
class NoDriverEnvironment {
 public:
  NoDriverEnvironment() {
    for (const char* name : {"VK_DRIVER_FILES", "VK_ICD_FILENAMES"}) {
      const char* old = std::getenv(name);
      saved_.push_back({name, old ? std::optional<std::string>(old) : std::nullopt});
      setenv(name, "/nonexistent/no_driver_icd.json", 1);
    }
  }
  ~NoDriverEnvironment() {
    for (const auto& [name, value] : saved_) {
      if (value) setenv(name.c_str(), value->c_str(), 1);
      else unsetenv(name.c_str());
    }
  }

 private:
  std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};

TEST(ContextWithoutDriver, SaysThatNoVulkanDeviceExists) {
  NoDriverEnvironment no_driver;
  try {
    Context ctx;
    ADD_FAILURE() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no Vulkan device found"), std::string::npos) << e.what();
  }
}

}  // namespace
