// damn_arbiter/Arbiter: hosts one ArbiterCore. It decodes VoteArray (and, on a coupled
// arbiter, VoteGrid) messages within
// ~max_options (bounded_message.h), refuses connections with another md5sum, converts the
// rest into Ballots that carry the sending node's name, runs a cycle at ~rate (and on accepted
// votes when ~cycle_on_vote, at most one per ~min_cycle_interval: CycleCoalescer), and
// publishes ArbiterState. The arbitration itself lives in the core library (fusion.cpp). Every
// callback, dynamic_reconfigure's and set_weights' too, runs on the nodelet's single-threaded
// node handles, so none overlaps another and the core needs no lock.
#include <damn_msgs/ArbiterState.h>
#include <damn_msgs/SetWeights.h>
#include <damn_msgs/VoteArray.h>
#include <damn_msgs/VoteGrid.h>
#include <dynamic_reconfigure/server.h>
#include <nodelet/nodelet.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <pluginlib/class_list_macros.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "damn_arbiter/ArbiterConfig.h"
#include "damn_arbiter/arbiter_core.h"
#include "damn_arbiter/bounded_subscriber.h"
#include "damn_arbiter/conversions.h"
#include "damn_arbiter/cycle_coalescer.h"
#include "damn_arbiter/link_watch.h"
#include "damn_arbiter/params_ros.h"
#include "damn_common/bad_input.h"
#include "damn_common/cycle_stats.h"
#include "damn_common/nodelet_diagnostics.h"

namespace damn_arbiter {

// The votes subscription's own queue, drained in batches on the nodelet's thread: one nodelet
// dispatch per batch, not per vote. Per-vote dispatch (two thread hand-offs in the nodelet
// manager) capped a loaded 2-core machine at a few thousand votes/s with the CPU idle.
class VotesQueue : public ros::CallbackQueue {
 public:
  explicit VotesQueue(std::function<void()> post_drain) : post_drain_(std::move(post_drain)) {}
  void addCallback(const ros::CallbackInterfacePtr& callback, uint64_t owner_id) override {
    ros::CallbackQueue::addCallback(callback, owner_id);
    if (!drain_posted_.exchange(true)) post_drain_();
  }
  // On the nodelet's thread: every vote queued so far, through the subscription's callback.
  void drain() {
    drain_posted_ = false;
    callAvailable();
  }

 private:
  std::function<void()> post_drain_;
  std::atomic<bool> drain_posted_{false};
};

class FunctionCallback : public ros::CallbackInterface {
 public:
  explicit FunctionCallback(std::function<void()> f) : f_(std::move(f)) {}
  CallResult call() override {
    f_();
    return Success;
  }

 private:
  std::function<void()> f_;
};

class ArbiterNodelet : public nodelet::Nodelet {
 public:
  ~ArbiterNodelet() override {
    for (ros::Subscriber& sub : votes_subs_) sub.shutdown();
    if (votes_queue_) getNodeHandle().getCallbackQueue()->removeByID(reinterpret_cast<uint64_t>(this));
  }

 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      core_ = std::make_unique<ArbiterCore>(loadArbiterParams(pnh));
    } catch (const std::exception& e) {
      NODELET_FATAL("bad parameter for arbiter '%s': %s", getName().c_str(), e.what());
      throw;
    }
    const ArbiterParams& p = core_->params();
    const std::string base = "damn/" + p.space;
    state_pub_ = nh.advertise<damn_msgs::ArbiterState>(base + "/state", 10);
    // A 1-D arbiter: VoteArrays on damn/<space>/votes. A coupled one: VoteGrids there, and
    // VoteArrays on each axis' own topic, damn/<axis>/votes.
    if (core_->coupled()) {
      topics_.push_back({nh.resolveName(base + "/votes"), "", true});
      for (const AxisParams& a : core_->axes())
        topics_.push_back({nh.resolveName("damn/" + a.name + "/votes"), a.name, false});
    } else {
      topics_.push_back({nh.resolveName(base + "/votes"), "", false});
    }
    votes_queue_ = std::make_unique<VotesQueue>([this] {
      getNodeHandle().getCallbackQueue()->addCallback(boost::make_shared<FunctionCallback>([this] { drainVotes(); }),
                                                      reinterpret_cast<uint64_t>(this));
    });
    link_watch_ = LinkWatch(p.resubscribe_after);
    subscribeVotes();
    weights_srv_ = nh.advertiseService(base + "/set_weights", &ArbiterNodelet::onSetWeights, this);

    rejections_ = damn_common::BadInputReporter(getName(), "arbiter '" + p.space + "'", "rejected votes from");
    diagnostics_.start(nh, pnh, getName(), "damn_arbiter_" + p.space, "arbiter " + p.space,
                       [this](diagnostic_updater::DiagnosticStatusWrapper& stat) { diagnose(stat); });

    coalescer_ = CycleCoalescer(p.min_cycle_interval);
    // Steady, not ROS time: the interval bounds CPU load, and sim time may advance in coarse steps.
    // Periodic, running only while votes wait, rather than a one-shot timer restarted for every
    // interval (a TimerManager add and remove, with their locks, per vote cycle).
    coalesce_timer_ = nh.createSteadyTimer(
        ros::WallDuration(p.min_cycle_interval > 0 ? p.min_cycle_interval : 1.0),
        [this](const ros::SteadyTimerEvent&) { onCoalesceTimer(); }, false, false);
    current_rate_ = p.rate;
    timer_ = nh.createTimer(ros::Duration(1.0 / p.rate), &ArbiterNodelet::onTimer, this);
    reconfigure_ = std::make_unique<dynamic_reconfigure::Server<ArbiterConfig>>(reconfigure_mutex_, pnh);
    ArbiterConfig initial;
    initial.rate = p.rate;
    initial.smoothing_sigma = core_->axes()[0].smoothing_sigma;
    initial.smoothing_sigma_2 = core_->axes().size() > 1 ? core_->axes()[1].smoothing_sigma : 0.0;
    initial.vote_timeout = p.vote_timeout;
    initial.mode = modeName(p.mode);
    reconfigure_->updateConfig(initial);
    reconfigure_->setCallback([this](ArbiterConfig& c, uint32_t level) { onReconfigure(c, level); });

    std::string grid;
    for (const AxisParams& a : core_->axes())
      grid += (grid.empty() ? "" : " x ") + a.name + " " + std::to_string(a.count) + " in [" + std::to_string(a.min) +
              ", " + std::to_string(a.max) + "]";
    NODELET_INFO("arbiter '%s'%s: %s, %zu behaviors, mode %s, %g Hz", p.space.c_str(),
                 core_->coupled() ? " (coupled)" : "", grid.c_str(), p.behaviors.size(), modeName(p.mode).c_str(),
                 p.rate);
  }

  struct VoteTopic {
    std::string resolved;
    std::string axis;  // a coupled arbiter's VoteArrays: the axis they vote on; "" otherwise
    bool grid;         // VoteGrid, else VoteArray
  };

  void subscribeVotes() {
    // Room for every behavior to send kQueuePerBehavior votes while this callback thread waits
    // for the CPU (on a loaded machine, tens of ms): roscpp drops the oldest beyond it.
    const std::size_t queue = std::max<std::size_t>(100, kQueuePerBehavior * core_->params().behaviors.size());
    DecodeLimits limits;
    limits.max_array = static_cast<std::uint32_t>(core_->params().max_options);
    votes_subs_.clear();
    for (const VoteTopic& t : topics_) {
      if (t.grid)
        votes_subs_.push_back(subscribeBounded<damn_msgs::VoteGrid>(
            getNodeHandle(), t.resolved, static_cast<std::uint32_t>(queue), limits,
            [this, &t](const BoundedEvent<damn_msgs::VoteGrid>& e) { onVoteEvent(e, t); }, votes_queue_.get()));
      else
        votes_subs_.push_back(subscribeBounded<damn_msgs::VoteArray>(
            getNodeHandle(), t.resolved, static_cast<std::uint32_t>(queue), limits,
            [this, &t](const BoundedEvent<damn_msgs::VoteArray>& e) { onVoteEvent(e, t); }, votes_queue_.get()));
    }
  }

  // Every queued vote, then at most one cycle for the whole batch (coalesced as one vote).
  void drainVotes() {
    votes_queue_->drain();
    if (!vote_waiting_) return;
    vote_waiting_ = false;
    const double wait = coalescer_.onVote(ros::SteadyTime::now().toSec());
    if (wait == 0.0) {
      cycle(ros::Time::now(), pending_);
    } else {
      ++coalesced_batches_;
      if (wait > 0.0 && !coalesce_timer_running_) {
        coalesce_timer_.start();
        coalesce_timer_running_ = true;
      }
    }
  }

  template <typename M>
  void onVoteEvent(const BoundedEvent<M>& event, const VoteTopic& topic) {
    // Votes that waited in the queue mean this thread is behind, not that a link is silent.
    if ((ros::Time::now() - event.getReceiptTime()).toSec() > kBehindLag) behind_at_ = ros::SteadyTime::now().toSec();
    onVotes(event, topic);
  }

  template <typename M>
  void onVotes(const BoundedEvent<M>& event, const VoteTopic& votes_topic) {
    const ros::Time now = ros::Time::now();
    const std::string sender = senderOf(event);
    const std::string& topic = votes_topic.resolved;
    const Bounded<M>& in = *event.getMessage();
    const std::string refused = checkConnection<M>(event);
    if (!refused.empty()) {
      ++wrong_md5_;
      rejections_.report(topic + " from " + sender, refused);
      return;
    }
    if (!in.error.empty()) {
      ++malformed_;
      rejections_.report(topic + " from " + sender, "malformed message dropped: " + in.error);
      return;
    }
    Ballot ballot = toBallot(in.msg);
    ballot.sender = sender;
    ballot.axis = votes_topic.axis;
    const RejectReason r = core_->submit(ballot, now.toSec());
    if (r != RejectReason::kNone) {
      // Throttled per behavior and sender, so that one noisy behavior does not hide another;
      // names beyond the tracked unknown ones share one source.
      const std::string& name = in.msg.behavior;
      const bool other = r == RejectReason::kUnknownBehavior && !core_->tracksUnknown(name);
      const std::string source =
          other ? "other unknown behaviors on " + topic : "behavior '" + name + "' from " + sender + " on " + topic;
      rejections_.report(source, reasonText(r) + senderNote(r, name));
      return;
    }
    // Only senders whose votes were accepted are watched for a silent link: a refused or
    // spoofing node that goes quiet must not make the arbiter resubscribe over and over.
    link_watch_.heard(sender, ros::SteadyTime::now().toSec());
    if (!core_->params().cycle_on_vote) return;
    const Trigger trigger{in.msg.header.stamp, in.msg.behavior};
    if (core_->params().min_cycle_interval > 0.0) {
      vote_waiting_ = true;  // drainVotes() cycles after the batch
      pending_ = trigger;
    } else {
      cycle(now, trigger);  // one cycle per vote, as before coalescing
    }
  }

  // Whom a refused behavior is bound to, for the warning.
  std::string senderNote(RejectReason r, const std::string& name) const {
    if (r != RejectReason::kWrongSender) return "";
    for (const BehaviorStatus& b : core_->behaviors()) {
      if (b.params.name != name) continue;
      std::string allowed = b.bound_node;
      for (const std::string& n : b.params.nodes) allowed += (allowed.empty() ? "" : ", ") + n;
      return " (allowed: " + allowed + ")";
    }
    return "";
  }

  void onTimer(const ros::TimerEvent& e) {
    ++timer_cycles_;
    if (!e.last_real.isZero()) {
      const double period_ms = (e.current_real - e.last_real).toSec() * 1e3;
      period_sum_ += period_ms;
      period_sum_sq_ += period_ms * period_ms;
      ++periods_;
    }
    watchLinks();
    cycle(ros::Time::now(), Trigger());
  }

  // Each interval while votes wait: one cycle counts them all; once none waits, the timer stops.
  void onCoalesceTimer() {
    if (coalescer_.pending()) {
      cycle(ros::Time::now(), pending_);
    } else {
      coalesce_timer_.stop();
      coalesce_timer_running_ = false;
    }
  }

  // The votes whose arrival runs a cycle (the newest of a coalesced batch; empty: the timer):
  // their stamp and behavior go into the state, so that a command can be traced to its input.
  struct Trigger {
    ros::Time stamp;
    std::string behavior;
  };

  void cycle(const ros::Time& now, const Trigger& trigger) {
    coalescer_.onCycle(ros::SteadyTime::now().toSec());
    const auto t0 = damn_common::CycleStats::Clock::now();
    core_->arbitrate(now.toSec());
    compute_.stop(t0);
    toMsg(*core_, now, &state_);
    state_.votes_stamp = trigger.stamp;
    state_.votes_behavior = trigger.behavior;
    if (!state_.valid)
      NODELET_WARN_THROTTLE(5.0, "arbiter '%s' has no valid command: %s", state_.space.c_str(), state_.reason.c_str());
    state_pub_.publish(state_);
  }

  // A publisher node silent for ~resubscribe_after but still registered on the votes topic has
  // most likely lost its link without a reset (LinkWatch): subscribe again, so that the
  // connection is new, not a TCP retry backed off for many seconds, when the route returns.
  void watchLinks() {
    const double now = ros::SteadyTime::now().toSec();
    const std::vector<std::string> silent = link_watch_.silent(now);
    if (silent.empty() || now - behind_at_ < core_->params().resubscribe_after) return;
    link_watch_.checked(now);
    std::set<std::string> publishers;
    if (!votePublishers(&publishers)) return;
    std::string stale;
    for (const std::string& node : silent) {
      if (!publishers.count(node))
        link_watch_.forget(node);  // it ended or stopped publishing: no link to heal
      else
        stale += (stale.empty() ? "" : ", ") + node;
    }
    if (stale.empty()) return;
    ++resubscriptions_;
    NODELET_WARN_THROTTLE(5.0, "arbiter '%s': no votes for %.2f s from %s, still publishing votes: resubscribing",
                          core_->params().space.c_str(), core_->params().resubscribe_after, stale.c_str());
    subscribeVotes();  // the old subscriptions end as they are replaced
  }

  // The nodes the master lists as publishers of the votes topics; false if it cannot be asked.
  bool votePublishers(std::set<std::string>* out) {
    XmlRpc::XmlRpcValue args, result, payload;
    args[0] = ros::this_node::getName();
    if (!ros::master::execute("getSystemState", args, result, payload, false)) return false;
    XmlRpc::XmlRpcValue& pubs = payload[0];
    for (int i = 0; i < pubs.size(); ++i)
      if (std::any_of(topics_.begin(), topics_.end(),
                      [&](const VoteTopic& t) { return t.resolved == static_cast<std::string>(pubs[i][0]); }))
        for (int j = 0; j < pubs[i][1].size(); ++j) out->insert(static_cast<std::string>(pubs[i][1][j]));
    return true;
  }

  bool onSetWeights(damn_msgs::SetWeights::Request& req, damn_msgs::SetWeights::Response& res) {
    const std::vector<double> weights(req.weights.begin(), req.weights.end());
    res.success = core_->setWeights(req.behaviors, weights, req.name, &res.message);
    if (res.success)
      NODELET_INFO("arbiter '%s': weight set '%s': %s", core_->params().space.c_str(), req.name.c_str(),
                   res.message.c_str());
    else
      NODELET_WARN("arbiter '%s': set_weights refused: %s", core_->params().space.c_str(), res.message.c_str());
    return true;
  }

  void onReconfigure(ArbiterConfig& config, uint32_t) {
    try {
      std::vector<double> sigmas = core_->smoothingSigmas();
      sigmas[0] = config.smoothing_sigma;
      if (sigmas.size() > 1) sigmas[1] = config.smoothing_sigma_2;
      core_->setSmoothingSigmas(sigmas);
      core_->setVoteTimeout(config.vote_timeout);
      ArbitrationMode mode;
      if (parseMode(config.mode, &mode))
        core_->setMode(mode);
      else
        config.mode = modeName(core_->params().mode);
    } catch (const std::exception& e) {
      NODELET_WARN("arbiter '%s': reconfigure refused: %s", core_->params().space.c_str(), e.what());
    }
    if (config.rate != current_rate_) {
      current_rate_ = config.rate;
      timer_.setPeriod(ros::Duration(1.0 / config.rate));
    }
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    const double elapsed = diagnostics_.elapsed();
    const double rate = elapsed > 0 ? timer_cycles_ / elapsed : 0.0;
    const double all_rate = elapsed > 0 ? compute_.count() / elapsed : 0.0;
    const ArbiterParams& p = core_->params();
    const bool valid = core_->last().fusion.valid;
    if (!valid)
      stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "no valid command: %s",
                    core_->last().fusion.reason.c_str());
    else if (elapsed > 0 && rate < kRateWarning * current_rate_)
      stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "timer rate %.1f Hz below %.1f Hz", rate, current_rate_);
    else
      stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "arbitrating");
    stat.add("mode", modeName(p.mode));
    stat.add("weight set", core_->weightSet());
    stat.addf("timer rate achieved (Hz)", "%.2f", rate);
    stat.addf("cycles per second incl. on-vote (Hz)", "%.2f", all_rate);
    const double mean_period = periods_ ? period_sum_ / periods_ : 0.0;
    stat.addf("timer period sd (ms)", "%.3f",
              periods_ > 1 ? std::sqrt(std::max(0.0, period_sum_sq_ / periods_ - mean_period * mean_period)) : 0.0);
    stat.add("vote batches coalesced into a later cycle", coalesced_batches_);
    stat.add("resubscriptions (silent publishers)", resubscriptions_);
    stat.addf("fusion compute mean (us)", "%.2f", compute_.meanUs());
    stat.addf("fusion compute max (us)", "%.2f", compute_.maxUs());
    stat.addf("max lifetime (s)", "%g", core_->maxLifetime());
    stat.add("messages refused wrong_md5sum", wrong_md5_);
    stat.add("messages refused malformed", malformed_);
    for (const BehaviorStatus& b : core_->behaviors()) {
      const std::string n = "behavior " + b.params.name;
      stat.addf(n + " weight", "%g", b.params.weight);
      stat.add(n + " active", b.active);
      stat.addf(n + " age (s)", "%.3f", b.age);
      stat.addf(n + " rate (Hz)", "%.2f", b.rate_hz);
      stat.add(n + " accepted", b.accepted);
      if (!b.bound_node.empty()) stat.add(n + " bound to", b.bound_node);
      for (std::size_t r = 1; r < kRejectReasonCount; ++r)
        if (b.rejected[r]) stat.add(n + " rejected " + reasonName(static_cast<RejectReason>(r)), b.rejected[r]);
    }
    for (const auto& u : core_->unknownBehaviors()) stat.add("rejected unknown_behavior " + u.first, u.second);
    if (core_->unknownOther()) stat.add("rejected unknown_behavior (other names)", core_->unknownOther());
    timer_cycles_ = 0;
    period_sum_ = period_sum_sq_ = 0.0;
    periods_ = 0;
    compute_.reset();
  }

  static constexpr std::size_t kQueuePerBehavior = 20;  // votes: 100 ms at 200 Hz
  static constexpr double kBehindLag = 0.05;            // s from a vote's receipt to its callback
  // The diagnostics warn below this fraction of the configured cycle rate.
  static constexpr double kRateWarning = 0.8;

  std::unique_ptr<ArbiterCore> core_;
  damn_msgs::ArbiterState state_;
  ros::Publisher state_pub_;
  std::vector<ros::Subscriber> votes_subs_;  // one per entry of topics_
  std::vector<VoteTopic> topics_;            // resolved names
  LinkWatch link_watch_{0.0};
  std::uint64_t resubscriptions_ = 0;
  double behind_at_ = -1e9;  // steady s when a vote last waited > kBehindLag in the queue
  ros::ServiceServer weights_srv_;
  ros::Timer timer_;
  damn_common::NodeletDiagnostics diagnostics_;
  damn_common::BadInputReporter rejections_;
  damn_common::CycleStats compute_;           // every cycle, timer or on-vote
  boost::recursive_mutex reconfigure_mutex_;  // dynamic_reconfigure's API wants one
  std::unique_ptr<dynamic_reconfigure::Server<ArbiterConfig>> reconfigure_;
  CycleCoalescer coalescer_{0.0};
  ros::SteadyTimer coalesce_timer_;  // at ~min_cycle_interval while votes wait for a cycle
  bool coalesce_timer_running_ = false;
  double current_rate_ = 0.0;
  std::uint64_t timer_cycles_ = 0;
  std::uint64_t wrong_md5_ = 0, malformed_ = 0;    // messages refused before reaching the core
  double period_sum_ = 0.0, period_sum_sq_ = 0.0;  // ms, timer periods since the last diagnostics
  std::uint64_t periods_ = 0;
  std::unique_ptr<VotesQueue> votes_queue_;
  bool vote_waiting_ = false;            // a vote accepted in this batch, not yet cycled
  std::uint64_t coalesced_batches_ = 0;  // since start: batches that waited for a scheduled cycle
  Trigger pending_;                      // the newest votes accepted since the last vote cycle
};

}  // namespace damn_arbiter

PLUGINLIB_EXPORT_CLASS(damn_arbiter::ArbiterNodelet, nodelet::Nodelet)
