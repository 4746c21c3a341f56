#include "damn_behaviors/behavior.h"

#include <cmath>

#include "damn_common/params.h"

namespace damn_behaviors {

using damn_common::failParam;
using damn_common::readParam;

void Behavior::onInit() {
  startVoting(
      defaultRate(),
      [this](ros::NodeHandle& nh, ros::NodeHandle& pnh) {
        readParam(pnh, "lifetime", &lifetime_);
        if (lifetime_ < 0.0) failParam("lifetime", "must be >= 0 s");
        setup(nh, pnh);
        if (spaces_.empty()) throw std::runtime_error("behavior declares no command space");
      },
      [this](const ros::Time& now) {
        // An input vote came within the last period: this tick would only repeat it.
        if (!last_input_vote_.isZero() && now >= last_input_vote_ && (now - last_input_vote_).toSec() < 1.0 / rate())
          return;
        tick(now, now);
      },
      [this](diagnostic_updater::DiagnosticStatusWrapper& stat) { diagnoseBase(stat); });
  NODELET_INFO("behavior '%s' votes at %g Hz on %zu space(s)", behaviorName().c_str(), rate(), spaces_.size());
}

Behavior::Space& Behavior::addSpace(const damn_common::CommandSpace& space) {
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  auto s = std::make_unique<Space>();
  s->name = space.name;
  s->min = space.min;
  s->max = space.max;
  s->count = space.count;
  const std::string& name = s->name;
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

Behavior::Grid& Behavior::addGrid(const std::string& name, const std::vector<Space*>& axes) {
  if (name.empty() || name.find_first_of("/ ") != std::string::npos)
    throw std::runtime_error("~coupled_space: '" + name + "' must be a non-empty name without '/' or spaces");
  grid_ = std::make_unique<Grid>();
  grid_->name = name;
  std::size_t size = 1;
  for (Space* a : axes) {
    a->published = false;
    grid_->axes.push_back(a);
    size *= a->values.size();
  }
  grid_->votes.assign(size, 0.0f);
  grid_->pub = getNodeHandle().advertise<damn_msgs::VoteGrid>("damn/" + name + "/votes", 10);
  return *grid_;
}

Behavior::Grid* Behavior::addCoupledGrid(Space* turn, Space* speed) {
  std::string coupled;
  readParam(getPrivateNodeHandle(), "coupled_space", &coupled);
  return coupled.empty() ? nullptr : &addGrid(coupled, {turn, speed});
}

bool Behavior::publishable(const Space& s, std::string* why) const {
  return publishable(s.votes, s.values.size(), why);
}

bool Behavior::publishable(const std::vector<float>& votes, std::size_t size, std::string* why) {
  if (votes.size() != size) {
    *why = "wrong number of votes";
    return false;
  }
  for (float v : votes)
    if (!std::isfinite(v) || v < -1.0f || v > 1.0f) {
      *why = "a vote is NaN, Inf or outside [-1, 1]";
      return false;
    }
  return true;
}

void Behavior::voteOnInput(const ros::Time& stamp) {
  const auto t0 = damn_common::CycleStats::Clock::now();
  last_input_vote_ = ros::Time::now();
  ++input_votes_;
  tick(last_input_vote_, stamp.isZero() ? last_input_vote_ : stamp);  // an unstamped input: now
  computeStats().stop(t0);
}

void Behavior::tick(const ros::Time& now, const ros::Time& stamp) {
  for (auto& s : spaces_) s->enabled = true;
  const bool ready = vote(now);
  ++cycles_;
  if (!ready) {
    ++silent_;
    return;
  }
  for (auto& s : spaces_) {
    if (!s->enabled || !s->published) continue;
    std::string why;
    if (!publishable(*s, &why)) {
      ++bad_votes_;
      NODELET_ERROR_THROTTLE(1.0, "behavior '%s' computed bad votes for '%s' (%s): not published",
                             behaviorName().c_str(), s->name.c_str(), why.c_str());
      continue;
    }
    damn_msgs::VoteArray msg;
    msg.header.stamp = stamp;
    msg.behavior = behaviorName();
    msg.min = static_cast<float>(s->min);
    msg.max = static_cast<float>(s->max);
    msg.votes = s->votes;
    msg.lifetime = ros::Duration(lifetime_);
    s->pub.publish(msg);
    ++published_;
  }
  if (grid_) publishGrid(stamp);
}

void Behavior::publishGrid(const ros::Time& stamp) {
  damn_msgs::VoteGrid msg;
  std::size_t size = 1;
  for (const Space* a : grid_->axes) {
    if (!a->enabled) return;  // vote() switched an axis off: no grid this cycle
    damn_msgs::VoteAxis axis;
    axis.name = a->name;
    axis.min = static_cast<float>(a->min);
    axis.max = static_cast<float>(a->max);
    axis.count = static_cast<std::uint32_t>(a->count);
    msg.axes.push_back(axis);
    size *= a->values.size();
  }
  std::string why;
  if (!publishable(grid_->votes, size, &why)) {
    ++bad_votes_;
    NODELET_ERROR_THROTTLE(1.0, "behavior '%s' computed bad votes for the grid '%s' (%s): not published",
                           behaviorName().c_str(), grid_->name.c_str(), why.c_str());
    return;
  }
  msg.header.stamp = stamp;
  msg.behavior = behaviorName();
  msg.votes = grid_->votes;
  msg.lifetime = ros::Duration(lifetime_);
  grid_->pub.publish(msg);
  ++published_;
}

void Behavior::diagnoseBase(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const double elapsed = diagnosticsElapsed();
  if (bad_votes_)
    stat.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "computed bad votes");
  else if (cycles_ && silent_ == cycles_)
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no input yet: not voting");
  else
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "voting");
  stat.addf("vote rate (Hz)", "%.2f", elapsed > 0 ? (cycles_ - silent_) / elapsed : 0.0);
  stat.addf("vote compute mean (us)", "%.1f", computeStats().meanUs());
  stat.addf("vote compute max (us)", "%.1f", computeStats().maxUs());
  stat.add("messages published", published_);
  stat.addf("input vote rate (Hz)", "%.2f", elapsed > 0 ? input_votes_ / elapsed : 0.0);
  stat.add("bad vote vectors", bad_votes_);
  badInput().addTo(stat);
  diagnose(stat);
  cycles_ = silent_ = input_votes_ = 0;
  computeStats().reset();
}

}  // namespace damn_behaviors
