// damn_arbiter/FieldOfRegardArbiter: hosts one FieldOfRegard core (field_of_regard.h). It
// reads the vehicle pose from tf (odom -> base), transforms ground votes into odom with tf,
// runs a cycle at ~rate and publishes the chosen pan/tilt (sensor_msgs/JointState) and the
// state (damn_msgs/FieldOfRegardState). The arbitration itself lives in the core library.
// Votes are decoded within ~max_options (bounded_message.h) and carry the sending node's
// name. Callbacks run on the nodelet's single-threaded node handle: none overlaps another.
#include <damn_msgs/FieldOfRegardState.h>
#include <damn_msgs/GroundVotes.h>
#include <damn_msgs/PanTiltVotes.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <pluginlib/class_list_macros.hpp>

#include <cmath>
#include <memory>

#include "damn_arbiter/bounded_subscriber.h"
#include "damn_arbiter/conversions.h"
#include "damn_arbiter/field_of_regard.h"
#include "damn_arbiter/params_ros.h"
#include "damn_common/bad_input.h"
#include "damn_common/cycle_stats.h"
#include "damn_common/nodelet_diagnostics.h"
#include "damn_common/tf_pose.h"

namespace damn_arbiter {

namespace {

tf2::Transform toTf(const geometry_msgs::Transform& t) {
  return tf2::Transform(tf2::Quaternion(t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w),
                        tf2::Vector3(t.translation.x, t.translation.y, t.translation.z));
}
}  // namespace

class FieldOfRegardNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      core_ = std::make_unique<FieldOfRegard>(loadFieldOfRegardParams(pnh));
    } catch (const std::exception& e) {
      NODELET_FATAL("bad parameter for field-of-regard arbiter '%s': %s", getName().c_str(), e.what());
      throw;
    }
    const FieldOfRegardParams& p = core_->params();
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
    state_pub_ = nh.advertise<damn_msgs::FieldOfRegardState>("damn/field_of_regard/state", 10);
    command_pub_ = nh.advertise<sensor_msgs::JointState>("pan_tilt/command", 10);
    DecodeLimits limits;
    limits.max_array = static_cast<std::uint32_t>(p.max_options);
    ground_sub_ = subscribeBounded<damn_msgs::GroundVotes>(nh, "damn/field_of_regard/ground_votes", 100, limits,
                                                           [this](const GroundEvent& e) { onGround(e); });
    direct_sub_ = subscribeBounded<damn_msgs::PanTiltVotes>(nh, "damn/field_of_regard/pan_tilt_votes", 100, limits,
                                                            [this](const DirectEvent& e) { onDirect(e); });

    // The footprints are fixed in the vehicle frame: fill them into the state once.
    for (std::size_t i = 0; i < core_->space().size(); ++i)
      for (const Point2& v : core_->footprint(i)) state_.footprints.push_back(toPoint32(v));
    command_.name = {p.pan_joint, p.tilt_joint};
    command_.position = {p.fallback_pan, p.fallback_tilt};

    rejections_ = damn_common::BadInputReporter(getName(), "field-of-regard arbiter", "rejected");
    diagnostics_.start(nh, pnh, getName(), "damn_field_of_regard", "field-of-regard arbiter",
                       [this](diagnostic_updater::DiagnosticStatusWrapper& stat) { diagnose(stat); });
    timer_ = nh.createTimer(ros::Duration(1.0 / p.rate), &FieldOfRegardNodelet::onTimer, this);
    NODELET_INFO("field-of-regard arbiter: %d x %d pan-tilt options, %zu behaviors, map %g m at %g m, %g Hz",
                 p.pan_count, p.tilt_count, p.behaviors.size(), p.map_size, p.map_resolution, p.rate);
  }

  // false (and counted) if odom -> base is not available.
  bool updatePose() {
    const FieldOfRegardParams& p = core_->params();
    try {
      const auto t = tf_buffer_->lookupTransform(p.odom_frame, p.base_frame, ros::Time(0));
      double roll, pitch, yaw;
      tf2::Matrix3x3(toTf(t.transform).getRotation()).getRPY(roll, pitch, yaw);
      core_->setVehiclePose({t.transform.translation.x, t.transform.translation.y, yaw});
      has_pose_ = true;
      return true;
    } catch (const tf2::TransformException& e) {
      ++pose_failures_;
      NODELET_WARN_THROTTLE(1.0, "field-of-regard arbiter: no transform %s -> %s (%s); using the last pose",
                            p.odom_frame.c_str(), p.base_frame.c_str(), e.what());
      return false;
    }
  }

  using GroundEvent = BoundedEvent<damn_msgs::GroundVotes>;
  using DirectEvent = BoundedEvent<damn_msgs::PanTiltVotes>;

  // False (counted and reported) if the message must not reach the core.
  template <typename M, typename E>
  bool intact(const E& event, const char* topic) {
    std::string why = checkConnection<M>(event);
    if (!why.empty()) {
      ++wrong_md5_;
    } else if (!event.getMessage()->error.empty()) {
      why = "malformed message dropped: " + event.getMessage()->error;
      ++malformed_;
    }
    if (why.empty()) return true;
    rejections_.report(std::string(topic) + " from " + senderOf(event), why);
    return false;
  }
  std::string source(const char* what, const std::string& behavior, const std::string& sender, RejectReason r) const {
    if (r == RejectReason::kUnknownBehavior && !core_->tracksUnknown(behavior))
      return std::string(what) + " from other unknown behaviors";
    return std::string(what) + " from behavior '" + behavior + "' (" + sender + ")";
  }

  void onGround(const GroundEvent& event) {
    if (!intact<damn_msgs::GroundVotes>(event, "damn/field_of_regard/ground_votes")) return;
    const damn_msgs::GroundVotes* msg = &event.getMessage()->msg;
    const FieldOfRegardParams& p = core_->params();  // const after onInit
    GroundBallot g;
    RejectReason r = toGroundBallot(*msg, &g);
    g.sender = senderOf(event);
    const std::string frame = msg->header.frame_id.empty() ? p.odom_frame : msg->header.frame_id;
    if (r == RejectReason::kNone && frame != p.odom_frame) {
      // Waits up to kSensorTfWait for the transform at the votes' stamp.
      try {
        const tf2::Transform t = toTf(
            tf_buffer_
                ->lookupTransform(p.odom_frame, frame, msg->header.stamp, ros::Duration(damn_common::kSensorTfWait))
                .transform);
        for (GroundPolygonVote& v : g.polygons)
          for (Point2& q : v.polygon) {
            const tf2::Vector3 o = t * tf2::Vector3(q.x, q.y, 0.0);
            q = {o.x(), o.y()};
          }
      } catch (const tf2::TransformException&) {
        r = RejectReason::kTransform;
      }
    }
    const ros::Time now = ros::Time::now();
    if (r == RejectReason::kNone) {
      updatePose();  // votes outside the map around the vehicle are dropped: centre it first
      r = core_->submitGround(g, now.toSec());
    } else {
      core_->countRejection(msg->behavior, r);
    }
    if (r != RejectReason::kNone) rejections_.report(source("ground votes", msg->behavior, g.sender, r), reasonName(r));
  }

  void onDirect(const DirectEvent& event) {
    if (!intact<damn_msgs::PanTiltVotes>(event, "damn/field_of_regard/pan_tilt_votes")) return;
    PanTiltBallot d = toPanTiltBallot(event.getMessage()->msg);
    d.sender = senderOf(event);
    const RejectReason r = core_->submitPanTilt(d, ros::Time::now().toSec());
    if (r != RejectReason::kNone) rejections_.report(source("pan-tilt votes", d.behavior, d.sender, r), reasonName(r));
  }

  void onTimer(const ros::TimerEvent&) {
    const ros::Time now = ros::Time::now();
    updatePose();
    const auto t0 = damn_common::CycleStats::Clock::now();
    const FieldOfRegardResult& r = core_->arbitrate(now.toSec());
    compute_.stop(t0);

    const FieldOfRegardParams& p = core_->params();
    damn_msgs::FieldOfRegardState& s = state_;
    s.header.stamp = now;
    s.header.frame_id = p.odom_frame;
    s.base_frame = p.base_frame;
    s.pan_min = static_cast<float>(p.pan_min);
    s.pan_max = static_cast<float>(p.pan_max);
    s.pan_count = static_cast<std::uint32_t>(p.pan_count);
    s.tilt_min = static_cast<float>(p.tilt_min);
    s.tilt_max = static_cast<float>(p.tilt_max);
    s.tilt_count = static_cast<std::uint32_t>(p.tilt_count);
    s.smoothing_sigma_pan = p.smoothing_sigma_pan;
    s.smoothing_sigma_tilt = p.smoothing_sigma_tilt;
    s.combined.assign(r.fusion.combined.begin(), r.fusion.combined.end());
    s.smoothed.assign(r.fusion.smoothed.begin(), r.fusion.smoothed.end());
    s.vetoed.assign(r.fusion.vetoed.begin(), r.fusion.vetoed.end());
    s.valid = r.valid;
    s.peak_index = r.valid ? static_cast<std::int32_t>(r.fusion.peak_index) : -1;
    s.pan = r.pan;
    s.tilt = r.tilt;
    s.reason = r.reason;
    s.vehicle.x = r.pose.x;
    s.vehicle.y = r.pose.y;
    s.vehicle.theta = r.pose.yaw;
    s.chosen_footprint.points.clear();
    for (const Point2& v : core_->footprintInOdom(r.pan, r.tilt)) s.chosen_footprint.points.push_back(toPoint32(v));
    s.behaviors.clear();
    for (const FieldOfRegardBehaviorStatus& b : core_->behaviors()) {
      s.behaviors.push_back(toMsg(b, b.votes, b.rejectedTotal()));
      s.behaviors.back().accepted = static_cast<uint32_t>(b.accepted_ground + b.accepted_direct);
    }
    if (!r.valid) NODELET_WARN_THROTTLE(5.0, "field-of-regard arbiter has no valid command: %s", r.reason.c_str());
    state_pub_.publish(s);
    command_.header.stamp = now;
    command_.position = {r.pan, r.tilt};
    command_pub_.publish(command_);
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    const double elapsed = diagnostics_.elapsed();
    const double rate = elapsed > 0 ? compute_.count() / elapsed : 0.0;
    const FieldOfRegardParams& p = core_->params();
    const FieldOfRegardResult& r = core_->last();
    if (!has_pose_)
      stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "no transform %s -> %s yet", p.odom_frame.c_str(),
                    p.base_frame.c_str());
    else if (!r.valid)
      stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "no valid command: %s", r.reason.c_str());
    else if (elapsed > 0 && rate < kRateWarning * p.rate)
      stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "cycle rate %.1f Hz below %.1f Hz", rate, p.rate);
    else
      stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "arbitrating");
    stat.addf("cycle rate achieved (Hz)", "%.2f", rate);
    stat.addf("compute mean (us)", "%.1f", compute_.meanUs());
    stat.addf("compute max (us)", "%.1f", compute_.maxUs());
    stat.addf("pan (rad)", "%.4f", r.pan);
    stat.addf("tilt (rad)", "%.4f", r.tilt);
    stat.add("pose lookups failed", pose_failures_);
    stat.addf("max lifetime (s)", "%g", core_->maxLifetime());
    stat.add("messages refused wrong_md5sum", wrong_md5_);
    stat.add("messages refused malformed", malformed_);
    for (const FieldOfRegardBehaviorStatus& b : core_->behaviors()) {
      const std::string n = "behavior " + b.params.name;
      stat.addf(n + " weight", "%g", b.params.weight);
      stat.add(n + " active", b.active);
      stat.addf(n + " age (s)", "%.3f", b.age);
      stat.add(n + " accepted ground", b.accepted_ground);
      stat.add(n + " accepted pan-tilt", b.accepted_direct);
      stat.add(n + " map cells voted", b.map.voted());
      if (!b.bound_node.empty()) stat.add(n + " bound to", b.bound_node);
      for (std::size_t k = 1; k < kRejectReasonCount; ++k)
        if (b.rejected[k]) stat.add(n + " rejected " + reasonName(static_cast<RejectReason>(k)), b.rejected[k]);
    }
    for (const auto& u : core_->unknownBehaviors()) stat.add("rejected unknown_behavior " + u.first, u.second);
    if (core_->unknownOther()) stat.add("rejected unknown_behavior (other names)", core_->unknownOther());
    compute_.reset();
  }

  // The diagnostics warn below this fraction of the configured cycle rate.
  static constexpr double kRateWarning = 0.8;

  std::unique_ptr<FieldOfRegard> core_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  damn_msgs::FieldOfRegardState state_;
  sensor_msgs::JointState command_;
  ros::Publisher state_pub_, command_pub_;
  ros::Subscriber ground_sub_, direct_sub_;
  ros::Timer timer_;
  damn_common::NodeletDiagnostics diagnostics_;
  damn_common::BadInputReporter rejections_;
  damn_common::CycleStats compute_;
  bool has_pose_ = false;
  std::uint64_t pose_failures_ = 0;
  std::uint64_t wrong_md5_ = 0, malformed_ = 0;  // messages refused before reaching the core
};

}  // namespace damn_arbiter

PLUGINLIB_EXPORT_CLASS(damn_arbiter::FieldOfRegardNodelet, nodelet::Nodelet)
