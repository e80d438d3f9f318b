// Registers the shared-Context environment before gtest_main runs the tests.
#include "engine_test_support.hpp"

namespace enginetest {
namespace {
ContextEnvironment* const registered =
    static_cast<ContextEnvironment*>(::testing::AddGlobalTestEnvironment(new ContextEnvironment));
}  // namespace

ContextEnvironment& ContextEnvironment::instance() { return *registered; }

}  // namespace enginetest
