#include "damn_behaviors/behavior.h"

#include <chrono>
#include <cmath>

#include "damn_arbiter/ros_params.h"

namespace damn_behaviors {

using damn_arbiter::failParam;
using damn_arbiter::readParam;

void Behavior::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  const std::string& full = getName();
  name_ = full.substr(full.find_last_of('/') + 1);
  rate_ = defaultRate();
  try {
    readParam(pnh, "name", &name_);
    readParam(pnh, "rate", &rate_);
    readParam(pnh, "lifetime", &lifetime_);
    if (name_.empty()) failParam("name", "must not be empty");
    if (rate_ <= 0.0 || rate_ > 1000.0) failParam("rate", "must be in (0, 1000] Hz");
    if (lifetime_ < 0.0) failParam("lifetime", "must be >= 0 s");
    setup(nh, pnh);
    if (spaces_.empty()) throw std::runtime_error("behavior declares no command space");
  } catch (const std::exception& e) {
    NODELET_FATAL("behavior '%s' cannot start: %s", name_.c_str(), e.what());
    throw;
  }
  updater_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
  updater_->setHardwareID("damn_behavior_" + name_);
  updater_->add("behavior " + name_, this, &Behavior::diagnoseBase);
  timer_ = nh.createTimer(ros::Duration(1.0 / rate_), &Behavior::onTimer, this);
  diag_timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { updater_->update(); });
  NODELET_INFO("behavior '%s' votes at %g Hz on %zu space(s)", name_.c_str(), rate_, spaces_.size());
}

Behavior::Space& Behavior::addSpace(const std::string& name, double min, double max, int count) {
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  auto s = std::make_unique<Space>();
  s->name = name;
  s->min = min;
  s->max = max;
  s->count = count;
  readParam(pnh, name + "/min", &s->min);
  readParam(pnh, name + "/max", &s->max);
  readParam(pnh, name + "/count", &s->count);
  if (!(s->min < s->max)) failParam(name + "/min", "must be less than " + name + "/max");
  if (s->count < 2 || s->count > 100000) failParam(name + "/count", "must be between 2 and 100000");
  for (int i = 0; i < s->count; ++i) s->values.push_back(s->min + (s->max - s->min) * i / (s->count - 1));
  s->votes.assign(static_cast<std::size_t>(s->count), 0.0f);
  s->pub = getNodeHandle().advertise<damn_msgs::VoteArray>("damn/" + name + "/votes", 10);
  spaces_.push_back(std::move(s));
  return *spaces_.back();
}

void Behavior::reportBadInput(const std::string& source, const std::string& reason) {
  ++bad_inputs_[source + ": " + reason];
  const ros::WallTime now = ros::WallTime::now();
  ros::WallTime& last = last_warning_[source];
  if (!last.isZero() && (now - last).toSec() < 1.0) return;
  last = now;
  NODELET_WARN("behavior '%s' ignored input from %s: %s", name_.c_str(), source.c_str(), reason.c_str());
}

bool Behavior::publishable(const Space& s, std::string* why) const {
  if (s.votes.size() != s.values.size()) {
    *why = "wrong number of votes";
    return false;
  }
  for (float v : s.votes)
    if (!std::isfinite(v) || v < -1.0f || v > 1.0f) {
      *why = "a vote is NaN, Inf or outside [-1, 1]";
      return false;
    }
  return true;
}

void Behavior::onTimer(const ros::TimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::Time now = ros::Time::now();
  for (auto& s : spaces_) s->enabled = true;
  const auto t0 = std::chrono::steady_clock::now();
  const bool ready = vote(now);
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  compute_us_sum_ += us;
  compute_us_max_ = std::max(compute_us_max_, us);
  ++cycles_;
  if (!ready) {
    ++silent_;
    return;
  }
  for (auto& s : spaces_) {
    if (!s->enabled) continue;
    std::string why;
    if (!publishable(*s, &why)) {
      ++bad_votes_;
      NODELET_ERROR_THROTTLE(1.0, "behavior '%s' computed bad votes for '%s' (%s): not published", name_.c_str(),
                             s->name.c_str(), why.c_str());
      continue;
    }
    damn_msgs::VoteArray msg;
    msg.header.stamp = now;
    msg.behavior = name_;
    msg.min = static_cast<float>(s->min);
    msg.max = static_cast<float>(s->max);
    msg.votes = s->votes;
    msg.lifetime = ros::Duration(lifetime_);
    s->pub.publish(msg);
    ++published_;
  }
}

void Behavior::diagnoseBase(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::WallTime now = ros::WallTime::now();
  const double elapsed = last_diag_.isZero() ? 0.0 : (now - last_diag_).toSec();
  if (bad_votes_) stat.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "computed bad votes");
  else if (cycles_ && silent_ == cycles_) stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no input yet: not voting");
  else stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "voting");
  stat.addf("vote rate (Hz)", "%.2f", elapsed > 0 ? (cycles_ - silent_) / elapsed : 0.0);
  stat.addf("vote compute mean (us)", "%.1f", cycles_ ? compute_us_sum_ / cycles_ : 0.0);
  stat.addf("vote compute max (us)", "%.1f", compute_us_max_);
  stat.add("messages published", published_);
  stat.add("bad vote vectors", bad_votes_);
  for (const auto& b : bad_inputs_) stat.add("bad input " + b.first, b.second);
  diagnose(stat);
  last_diag_ = now;
  cycles_ = silent_ = 0;
  compute_us_sum_ = compute_us_max_ = 0.0;
}

}  // namespace damn_behaviors
