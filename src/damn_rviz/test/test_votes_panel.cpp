// The VotesPanel itself, in an offscreen QApplication (no rviz window, no X): it shows the
// Figure 2 arbiter's states, its weight sliders call the real damn/turn/set_weights, a
// refusal of set_weights is shown and the slider goes back, bad states show the error label
// and never reach the chart, and the space is saved to / loaded from the rviz config.
#include <damn_msgs/ArbiterState.h>
#include <damn_msgs/SetWeights.h>
#include <gtest/gtest.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rviz/config.h>

#include <QApplication>
#include <QLabel>
#include <QSlider>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <mutex>
#include <thread>

#include "damn_rviz/votes_chart.h"
#include "damn_rviz/votes_panel.h"

using namespace damn_rviz;

namespace {

// Processes Qt events until pred() or timeout.
bool waitFor(const std::function<bool()>& pred, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return pred();
}

QString text(VotesPanel& p, const char* name) {
  auto* l = p.findChild<QLabel*>(name);
  return l ? l->text() : QString("<no %1>").arg(name);
}

// The newest state of damn/turn/state, seen by the test itself (its own queue and spinner).
struct StateWatch {
  std::mutex m;
  damn_msgs::ArbiterState::ConstPtr last;
  ros::CallbackQueue q;
  ros::NodeHandle nh;
  ros::Subscriber sub;
  ros::AsyncSpinner spinner{1, &q};
  explicit StateWatch(const std::string& topic) {
    nh.setCallbackQueue(&q);
    sub = nh.subscribe<damn_msgs::ArbiterState>(topic, 5, [this](const damn_msgs::ArbiterState::ConstPtr& s) {
      std::lock_guard<std::mutex> l(m);
      last = s;
    });
    spinner.start();
  }
  double weight(const std::string& name) {
    std::lock_guard<std::mutex> l(m);
    if (!last) return -1;
    for (const auto& b : last->behaviors)
      if (b.name == name) return b.weight;
    return -1;
  }
  std::string weightSet() {
    std::lock_guard<std::mutex> l(m);
    return last ? last->weight_set : "?";
  }
};

damn_msgs::ArbiterState fakeState(const std::string& space, float combined1 = 0.5f) {
  damn_msgs::ArbiterState s;
  s.header.stamp = ros::Time::now();
  s.space = space;
  s.mode = "average";
  s.min = 0.f;
  s.max = 1.f;
  s.combined = {0.f, combined1, 1.f};
  s.smoothed = {0.f, 0.5f, 1.f};
  s.valid = true;
  s.peak_index = 2;
  s.command = 1.0;
  damn_msgs::BehaviorState b;
  b.name = "ghost";
  b.weight = 0.3f;
  b.active = true;
  b.age = 0.1;
  b.votes = {0.f, 0.5f, 1.f};
  s.behaviors = {b};
  return s;
}

}  // namespace

TEST(VotesPanel, SlidersShowAndSetTheFigure2Weights) {
  StateWatch watch("damn/turn/state");
  VotesPanel panel;
  panel.setName("Votes");
  panel.onInitialize();  // what rviz calls after creating the panel; default space turn
  panel.resize(500, 500);
  panel.show();
  ASSERT_TRUE(waitFor([&] { return panel.findChild<QSlider*>("weight_behavior_2") != nullptr; }, 20.0))
      << "no slider for behavior_2; info: " << text(panel, "info_label").toStdString();
  QSlider* s1 = panel.findChild<QSlider*>("weight_behavior_1");
  QSlider* s2 = panel.findChild<QSlider*>("weight_behavior_2");
  ASSERT_NE(s1, nullptr);
  EXPECT_EQ(s1->value(), 800);  // configured weights 0.8 / 0.2 of figure2.yaml
  EXPECT_EQ(s2->value(), 200);
  EXPECT_TRUE(panel.findChild<VotesChart*>("chart")->hasData());
  EXPECT_TRUE(panel.findChild<QLabel*>("error_label")->isHidden());
  EXPECT_TRUE(text(panel, "info_label").startsWith("mode damn")) << text(panel, "info_label").toStdString();
  EXPECT_EQ(text(panel, "topic_label"), "/damn/turn/state");
  ASSERT_TRUE(waitFor([&] { return text(panel, "state_behavior_1").startsWith("active"); }, 10.0))
      << text(panel, "state_behavior_1").toStdString();

  // The user moves behavior_2's slider (keyboard page steps: valueChanged as from the mouse).
  s2->setPageStep(150);
  s2->triggerAction(QAbstractSlider::SliderPageStepAdd);
  s2->triggerAction(QAbstractSlider::SliderPageStepAdd);
  EXPECT_EQ(s2->value(), 500);
  // The worker may answer the first page step's call (0.35) before it takes the newest value.
  ASSERT_TRUE(waitFor([&] { return text(panel, "call_label").startsWith("set_weights behavior_2 = 0.500"); }, 10.0))
      << text(panel, "call_label").toStdString();
  EXPECT_TRUE(text(panel, "call_label").contains("set 1 weights")) << text(panel, "call_label").toStdString();
  // The arbiter really changed: its states carry the new weight and the panel's weight set.
  ASSERT_TRUE(waitFor([&] { return std::fabs(watch.weight("behavior_2") - 0.5) < 1e-6; }, 10.0))
      << "arbiter weight of behavior_2: " << watch.weight("behavior_2");
  EXPECT_NEAR(watch.weight("behavior_1"), 0.8, 1e-6);  // the other behavior keeps its weight
  EXPECT_EQ(watch.weightSet(), "rviz");
  ASSERT_TRUE(waitFor([&] { return text(panel, "info_label").contains("weight set 'rviz'"); }, 10.0));
  // After the hold the slider follows the arbiter again, at the value the user chose.
  ASSERT_TRUE(waitFor([&] { return text(panel, "weight_value_behavior_2") == "w 0.500"; }, 10.0));
  EXPECT_EQ(s2->value(), 500);
  // Another arbiter client changes a weight: the slider follows.
  damn_msgs::SetWeights srv;
  srv.request.behaviors = {"behavior_1"};
  srv.request.weights = {0.25f};
  ASSERT_TRUE(ros::service::call("damn/turn/set_weights", srv));
  ASSERT_TRUE(srv.response.success);
  EXPECT_TRUE(waitFor([&] { return s1->value() == 250; }, 10.0)) << s1->value();
  EXPECT_FALSE(waitFor([&] { return text(panel, "info_label").contains("'rviz'"); }, 0.0));
}

TEST(VotesPanel, RefusedSetWeightsIsShownAndTheSliderGoesBack) {
  ros::NodeHandle nh;
  std::atomic<int> calls{0};
  damn_msgs::SetWeights::Request seen;
  std::mutex seen_mutex;
  ros::CallbackQueue q;
  ros::NodeHandle qnh;
  qnh.setCallbackQueue(&q);
  ros::ServiceServer srv = qnh.advertiseService<damn_msgs::SetWeights::Request, damn_msgs::SetWeights::Response>(
      "damn/fake/set_weights", [&](damn_msgs::SetWeights::Request& req, damn_msgs::SetWeights::Response& res) {
        std::lock_guard<std::mutex> l(seen_mutex);
        seen = req;
        ++calls;
        res.success = false;
        res.message = "unknown behavior 'ghost'";
        return true;
      });
  ros::AsyncSpinner spinner(1, &q);
  spinner.start();
  ros::Publisher pub = nh.advertise<damn_msgs::ArbiterState>("damn/fake/state", 1, true);

  VotesPanel panel;
  panel.setName("Fake");
  panel.setSpace("fake");
  panel.show();
  ASSERT_TRUE(waitFor(
      [&] {
        pub.publish(fakeState("fake"));
        return panel.findChild<QSlider*>("weight_ghost") != nullptr;
      },
      20.0));
  QSlider* s = panel.findChild<QSlider*>("weight_ghost");
  EXPECT_EQ(s->value(), 300);
  s->triggerAction(QAbstractSlider::SliderToMaximum);
  ASSERT_TRUE(waitFor([&] { return text(panel, "call_label").contains("failed"); }, 10.0))
      << text(panel, "call_label").toStdString();
  EXPECT_EQ(text(panel, "call_label"), "set_weights ghost = 1.000: failed: unknown behavior 'ghost'");
  EXPECT_EQ(s->value(), 300);  // nothing changed on the arbiter
  {
    std::lock_guard<std::mutex> l(seen_mutex);
    ASSERT_EQ(seen.behaviors.size(), 1u);
    EXPECT_EQ(seen.behaviors[0], "ghost");
    EXPECT_FLOAT_EQ(seen.weights[0], 1.0f);
    EXPECT_EQ(seen.name, "rviz");
  }
  EXPECT_EQ(calls.load(), 1);

  // No service at all: the panel says so (and does not hang).
  panel.setSpace("nosrv");
  ros::Publisher pub2 = nh.advertise<damn_msgs::ArbiterState>("damn/nosrv/state", 1, true);
  ASSERT_TRUE(waitFor(
      [&] {
        pub2.publish(fakeState("nosrv"));
        return panel.findChild<QSlider*>("weight_ghost") != nullptr;
      },
      20.0));
  panel.findChild<QSlider*>("weight_ghost")->triggerAction(QAbstractSlider::SliderToMinimum);
  ASSERT_TRUE(waitFor([&] { return text(panel, "call_label").contains("did not answer"); }, 10.0))
      << text(panel, "call_label").toStdString();
}

TEST(VotesPanel, BadStatesShowAnErrorAndNeverReachTheChart) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<damn_msgs::ArbiterState>("damn/bad/state", 1, true);
  VotesPanel panel;
  panel.setName("Bad");
  panel.setSpace("bad");
  panel.show();
  auto* chart = panel.findChild<VotesChart*>("chart");
  auto* error = panel.findChild<QLabel*>("error_label");
  ASSERT_TRUE(waitFor(
      [&] {
        pub.publish(fakeState("bad"));
        return chart->hasData();
      },
      20.0));
  EXPECT_TRUE(error->isHidden());

  damn_msgs::ArbiterState nan = fakeState("bad", std::numeric_limits<float>::quiet_NaN());
  ASSERT_TRUE(waitFor(
      [&] {
        pub.publish(nan);
        return !error->isHidden();
      },
      10.0));
  EXPECT_EQ(error->text(), "Error: combined contains NaN or Inf");
  EXPECT_FALSE(chart->hasData());

  damn_msgs::ArbiterState mismatched = fakeState("bad");
  mismatched.behaviors[0].votes.push_back(0.f);
  ASSERT_TRUE(waitFor(
      [&] {
        pub.publish(mismatched);
        return error->text().contains("has 4 votes");
      },
      10.0));
  EXPECT_EQ(error->text(), "Error: behavior 'ghost' has 4 votes, combined 3");
  EXPECT_FALSE(chart->hasData());

  damn_msgs::ArbiterState empty = fakeState("bad");
  empty.combined.clear();
  ASSERT_TRUE(waitFor(
      [&] {
        pub.publish(empty);
        return error->text().contains("empty");
      },
      10.0));
  EXPECT_FALSE(chart->hasData());

  ASSERT_TRUE(waitFor(
      [&] {
        pub.publish(fakeState("bad"));
        return chart->hasData();
      },
      10.0));
  EXPECT_TRUE(error->isHidden());
  // It painted (offscreen) and measured it.
  panel.repaint();
  EXPECT_GT(chart->paintCount(), 0u);
}

TEST(VotesPanel, SpaceIsSavedAndLoaded) {
  rviz::Config config;
  {
    VotesPanel panel;
    panel.setSpace("speed");
    panel.setMaxWeight(2.0);
    panel.save(config);
  }
  QString space;
  ASSERT_TRUE(config.mapGetString("Space", &space));
  EXPECT_EQ(space, "speed");
  float max_weight = 0;
  ASSERT_TRUE(config.mapGetFloat("Max Weight", &max_weight));
  EXPECT_FLOAT_EQ(max_weight, 2.0f);
  VotesPanel loaded;
  EXPECT_EQ(loaded.space(), "turn");  // default
  loaded.load(config);
  EXPECT_EQ(loaded.space(), "speed");
  EXPECT_EQ(text(loaded, "topic_label"), "/damn/speed/state");
  // A bad space name in a config is ignored.
  rviz::Config bad;
  bad.mapSetValue("Space", "no such/space");
  loaded.load(bad);
  EXPECT_EQ(loaded.space(), "speed");
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_votes_panel");
  ros::NodeHandle nh;  // keeps the node up for the whole test
  setenv("QT_QPA_PLATFORM", "offscreen", 1);
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
