#include "app/gui/param_tuner.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using pushsim::testing::sourcePath;

struct Inbox {
  std::mutex mutex;
  std::condition_variable cv;
  std::vector<PreparedChange> changes;
  void put(PreparedChange c) {
    std::lock_guard<std::mutex> lock(mutex);
    changes.push_back(std::move(c));
    cv.notify_all();
  }
};

void waitIdle(const ParamTuner& tuner, std::uint64_t serial) {
  for (int i = 0; i < 5000; ++i) {
    const TunerStatus s = tuner.status();
    if (!s.busy && s.last_done >= serial) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  FAIL() << "the tuner did not finish request " << serial;
}

TEST(ParamTuner, PreparesOffThreadAndKeepsOnlyTheNewestRequest) {
  const auto loop = std::make_shared<const SimLoop>(engine::loadScenario(sourcePath("scenarios/stand.yaml")));
  Inbox inbox;
  ParamTuner tuner([&](PreparedChange c) { inbox.put(std::move(c)); });
  control::ParamValues p = loop->controllerParams();
  for (int i = 1; i <= 50; ++i) {
    p["kd"].setConstant(10.0 + i);
    tuner.request(loop, 7, static_cast<std::uint64_t>(i), p);
  }
  waitIdle(tuner, 50);
  std::lock_guard<std::mutex> lock(inbox.mutex);
  ASSERT_FALSE(inbox.changes.empty());
  // requests made while one was prepared replaced each other: the last one always arrives
  EXPECT_LT(inbox.changes.size(), 50u);
  const PreparedChange& last = inbox.changes.back();
  EXPECT_EQ(last.serial, 50u);
  EXPECT_EQ(last.generation, 7u);
  EXPECT_DOUBLE_EQ(last.params.at("kd")[0], 60.0);
  for (std::size_t i = 1; i < inbox.changes.size(); ++i) {
    EXPECT_GT(inbox.changes[i].serial, inbox.changes[i - 1].serial);
  }
  // the update really applies the values to a controller of the same kind
  SimLoop other(loop->scenario());
  other.applyControllerUpdate(last.params, last.update);
  EXPECT_DOUBLE_EQ(other.controllerParams().at("kd")[3], 60.0);
}

TEST(ParamTuner, RejectedParametersReportTheReason) {
  const auto loop = std::make_shared<const SimLoop>(engine::loadScenario(sourcePath("scenarios/stand.yaml")));
  Inbox inbox;
  ParamTuner tuner([&](PreparedChange c) { inbox.put(std::move(c)); });
  control::ParamValues p = loop->controllerParams();
  p["kp"][2] = -5.0;
  tuner.request(loop, 1, 3, p);
  waitIdle(tuner, 3);
  const TunerStatus s = tuner.status();
  EXPECT_NE(s.error.find("kp"), std::string::npos) << s.error;
  std::lock_guard<std::mutex> lock(inbox.mutex);
  EXPECT_TRUE(inbox.changes.empty());
}

}  // namespace
}  // namespace pushsim::app
