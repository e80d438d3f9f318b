// The deletion queue keeps each retired object until the frame that last
// used it is done, and destroys it then (oldest first), not before.
#include <gtest/gtest.h>

#include <engine/deletion_queue.hpp>

#include <memory>
#include <vector>

namespace {

// Records its own destruction, so a test can count what the queue destroyed and when.
struct Probe {
  Probe(std::vector<int>* destroyed, int name) : destroyed(destroyed), name(name) {}
  Probe(const Probe&) = delete;
  Probe& operator=(const Probe&) = delete;
  ~Probe() { destroyed->push_back(name); }
  std::vector<int>* destroyed;
  int name;
};

}  // namespace

TEST(DeletionQueue, DestroysEachObjectOnlyOnceItsFrameIsDone) {
  std::vector<int> destroyed;
  engine::DeletionQueue queue;
  queue.retire(std::make_unique<Probe>(&destroyed, 1), 3);  // last used by frame 3
  queue.retire(std::make_unique<Probe>(&destroyed, 2), 3);
  queue.retire(std::make_unique<Probe>(&destroyed, 3), 5);
  EXPECT_TRUE(destroyed.empty()) << "retiring destroys nothing";
  EXPECT_EQ(queue.size(), 3u);
  queue.release(2);
  EXPECT_TRUE(destroyed.empty()) << "frame 3 is not done yet";
  queue.release(3);
  EXPECT_EQ(destroyed, (std::vector<int>{1, 2}));
  queue.release(4);
  EXPECT_EQ(destroyed.size(), 2u);
  queue.release(5);
  EXPECT_EQ(destroyed, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(queue.size(), 0u);
}

TEST(DeletionQueue, ReleaseAllAndTheQueuesEndDestroyWhatIsLeft) {
  std::vector<int> destroyed;
  {
    engine::DeletionQueue queue;
    queue.retire(std::make_unique<Probe>(&destroyed, 1), 10);
    queue.retire(std::unique_ptr<Probe>(), 10);  // nothing to keep
    EXPECT_EQ(queue.size(), 1u);
    queue.release_all();
    EXPECT_EQ(destroyed, (std::vector<int>{1}));
    queue.retire(std::make_unique<Probe>(&destroyed, 2), 11);
  }
  EXPECT_EQ(destroyed, (std::vector<int>{1, 2}));
}
