// Field-of-regard behaviors (paper, sec. 2.1, Figure 3): they vote on the ground the pan/tilt
// cameras should look at, as damn_msgs/GroundVotes on damn/field_of_regard/ground_votes, for
// the field-of-regard arbiter (damn_arbiter/FieldOfRegardArbiter). Cores:
// field_of_regard_votes.h.
//   damn_behaviors/LookAtGoal: a disc around the current goal (or ahead towards it).
//   damn_behaviors/AvoidLookingAtObstacles: negative votes on the remembered obstacle cells on
//     the commanded arc, which make the direction of travel impassable.
// Every message restates the behavior's whole opinion (clear: true).
#include <damn_msgs/GroundVotes.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <sensor_msgs/PointCloud2.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <map>
#include <memory>
#include <mutex>

#include "damn_arbiter/ros_params.h"
#include "damn_behaviors/cloud_obstacles.h"
#include "damn_behaviors/field_of_regard_votes.h"
#include "damn_behaviors/goal_input.h"
#include "damn_behaviors/obstacle_memory.h"
#include "damn_behaviors/vehicle_state.h"

namespace damn_behaviors {

namespace {

// What both nodelets share (by composition): ~name, ~rate, the publisher, bad-input
// reporting and the diagnostics status "behavior <name>".
struct GroundVoter {
  std::string name;
  double rate = 2.0;
  ros::Publisher pub;
  std::unique_ptr<diagnostic_updater::Updater> updater;
  std::map<std::string, std::uint64_t> bad_inputs;
  std::map<std::string, ros::WallTime> last_warning;
  std::uint64_t published = 0, silent = 0;
  std::string status;

  void init(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& nodelet_name) {
    name = nodelet_name.substr(nodelet_name.find_last_of('/') + 1);
    damn_arbiter::readParam(pnh, "name", &name);
    damn_arbiter::readParam(pnh, "rate", &rate);
    if (name.empty()) damn_arbiter::failParam("name", "must not be empty");
    if (!(rate > 0.0 && rate <= 100.0)) damn_arbiter::failParam("rate", "must be in (0, 100] Hz");
    pub = nh.advertise<damn_msgs::GroundVotes>("damn/field_of_regard/ground_votes", 10);
  }
  // Call with the nodelet's mutex held.
  bool report(const std::string& source, const std::string& reason) {
    ++bad_inputs[source + ": " + reason];
    const ros::WallTime now = ros::WallTime::now();
    ros::WallTime& last = last_warning[source];
    if (!last.isZero() && (now - last).toSec() < 1.0) return false;
    last = now;
    return true;
  }
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) const {
    if (published == 0) stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, status.empty() ? "not voting yet" : status);
    else stat.summary(diagnostic_msgs::DiagnosticStatus::OK, status.empty() ? "voting" : status);
    stat.add("messages published", published);
    stat.add("cycles without a vote", silent);
    for (const auto& b : bad_inputs) stat.add("bad input " + b.first, b.second);
  }
};

geometry_msgs::Point32 point32(const Point2& p) {
  geometry_msgs::Point32 q;
  q.x = p.x;
  q.y = p.y;
  q.z = 0.0f;
  return q;
}

}  // namespace

// ---------------------------------------------------------------------------------------
class LookAtGoalNodelet : public nodelet::Nodelet {
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    using damn_arbiter::readParam;
    try {
      voter_.init(nh, pnh, getName());
      readParam(pnh, "patch_radius", &p_.patch_radius);
      readParam(pnh, "max_distance", &p_.max_distance);
      readParam(pnh, "vote", &p_.vote);
      readParam(pnh, "polygon_sides", &p_.polygon_sides);
      readParam(pnh, "map_frame", &map_frame_);
      readParam(pnh, "base_frame", &base_frame_);
      readParam(pnh, "arrival_radius", &arrival_radius_);
      const std::string err = p_.check();
      if (!err.empty()) throw std::runtime_error("~" + err);
      if (!(arrival_radius_ >= 0.0)) damn_arbiter::failParam("arrival_radius", "must be >= 0 m");
      goals_.setup(nh, pnh, map_frame_, &mutex_, [this](const std::string& s, const std::string& r) {
        if (voter_.report(s, r)) NODELET_WARN("behavior '%s' ignored input from %s: %s", voter_.name.c_str(), s.c_str(), r.c_str());
      });
    } catch (const std::exception& e) {
      NODELET_FATAL("behavior '%s' cannot start: %s", voter_.name.c_str(), e.what());
      throw;
    }
    tf_ = std::make_unique<tf2_ros::Buffer>();
    listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_, nh);
    voter_.updater = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
    voter_.updater->setHardwareID("damn_behavior_" + voter_.name);
    voter_.updater->add("behavior " + voter_.name, [this](diagnostic_updater::DiagnosticStatusWrapper& stat) {
      std::lock_guard<std::mutex> lock(mutex_);
      voter_.diagnose(stat);
      stat.addf("goal", "%zu of %zu", goals_.tracker().index(), goals_.tracker().count());
    });
    timer_ = nh.createTimer(ros::Duration(1.0 / voter_.rate), &LookAtGoalNodelet::onTimer, this);
    diag_timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { voter_.updater->update(); });
    NODELET_INFO("field-of-regard behavior '%s' (look at goal) at %g Hz", voter_.name.c_str(), voter_.rate);
  }

  void onTimer(const ros::TimerEvent&) {
    geometry_msgs::TransformStamped t;
    try {
      t = tf_->lookupTransform(map_frame_, base_frame_, ros::Time(0));
    } catch (const tf2::TransformException& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      ++voter_.silent;
      voter_.status = "no " + map_frame_ + " -> " + base_frame_ + " transform";
      NODELET_WARN_THROTTLE(5.0, "look at goal: %s: %s", voter_.status.c_str(), e.what());
      return;
    }
    tf2::Quaternion q;
    tf2::fromMsg(t.transform.rotation, q);
    const Pose2D pose{t.transform.translation.x, t.transform.translation.y, tf2::getYaw(q)};
    std::lock_guard<std::mutex> lock(mutex_);
    goals_.tracker().update(pose, arrival_radius_);
    damn_msgs::GroundVotes msg;
    msg.header.stamp = t.header.stamp.isZero() ? ros::Time::now() : t.header.stamp;
    msg.header.frame_id = map_frame_;
    msg.behavior = voter_.name;
    msg.clear = true;
    if (!goals_.tracker().hasGoal()) {
      // No goal (or all reached): withdraw earlier votes once, then stay silent.
      ++voter_.silent;
      voter_.status = goals_.tracker().count() ? "all goals reached" : "no goal";
      if (had_goal_) voter_.pub.publish(msg);
      had_goal_ = false;
      return;
    }
    const Pose2D& g = goals_.tracker().current();
    damn_msgs::GroundPolygon gp;
    for (const Point2& v : lookAtGoalPolygon(p_, pose, g.x, g.y)) gp.polygon.points.push_back(point32(v));
    gp.vote = static_cast<float>(p_.vote);
    msg.polygons.push_back(gp);
    voter_.pub.publish(msg);
    ++voter_.published;
    voter_.status = "";
    had_goal_ = true;
  }

  std::mutex mutex_;
  GroundVoter voter_;
  LookAtGoalParams p_;
  std::string map_frame_ = "map", base_frame_ = "base_link";
  double arrival_radius_ = 2.0;
  GoalInput goals_;
  bool had_goal_ = false;
  std::unique_ptr<tf2_ros::Buffer> tf_;
  std::unique_ptr<tf2_ros::TransformListener> listener_;
  ros::Timer timer_, diag_timer_;
};

// ---------------------------------------------------------------------------------------
class AvoidLookingAtObstaclesNodelet : public nodelet::Nodelet {
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    using damn_arbiter::failParam;
    using damn_arbiter::readParam;
    try {
      voter_.init(nh, pnh, getName());
      readParam(pnh, "lookahead", &p_.lookahead);
      readParam(pnh, "min_distance", &p_.min_distance);
      readParam(pnh, "corridor_half_width", &p_.corridor_half_width);
      readParam(pnh, "cell", &p_.cell);
      readParam(pnh, "vote", &p_.vote);
      readParam(pnh, "max_cells", &p_.max_cells);
      readParam(pnh, "memory/resolution", &memory_params_.resolution);
      readParam(pnh, "memory/max_age", &memory_params_.max_age);
      readParam(pnh, "memory/radius", &memory_params_.radius);
      const std::string err = p_.check();
      if (!err.empty()) throw std::runtime_error("~" + err);
      if (!(memory_params_.resolution > 0)) failParam("memory/resolution", "must be > 0 m");
      if (!(memory_params_.max_age >= 0)) failParam("memory/max_age", "must be >= 0 s");
      if (!(memory_params_.radius > 0)) failParam("memory/radius", "must be > 0 m");
      cloud_.configure(pnh, "odom_frame", "odom");  // ~ground, ~voxel, ~max_range, ... (cloud_obstacles.h)
    } catch (const std::exception& e) {
      NODELET_FATAL("behavior '%s' cannot start: %s", voter_.name.c_str(), e.what());
      throw;
    }
    memory_ = std::make_unique<ObstacleMemory>(memory_params_);
    auto report = [this](const std::string& s, const std::string& r) {
      if (voter_.report(s, r)) NODELET_WARN("behavior '%s' ignored input from %s: %s", voter_.name.c_str(), s.c_str(), r.c_str());
    };
    cloud_.start(nh, [this, report](const std::string& s, const std::string& r) {
      std::lock_guard<std::mutex> lock(mutex_);
      report(s, r);
    });
    vehicle_.subscribe(nh, &mutex_, report);
    cloud_sub_ = nh.subscribe("points", 2, &AvoidLookingAtObstaclesNodelet::onCloud, this);
    voter_.updater = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
    voter_.updater->setHardwareID("damn_behavior_" + voter_.name);
    voter_.updater->add("behavior " + voter_.name, [this](diagnostic_updater::DiagnosticStatusWrapper& stat) {
      std::lock_guard<std::mutex> lock(mutex_);
      voter_.diagnose(stat);
      stat.add("remembered obstacle cells", memory_->size());
      stat.add("impassable cells voted", last_voted_);
      stat.addf("commanded curvature (1/m)", "%.4f", last_curvature_);
    });
    timer_ = nh.createTimer(ros::Duration(1.0 / voter_.rate), &AvoidLookingAtObstaclesNodelet::onTimer, this);
    diag_timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { voter_.updater->update(); });
    NODELET_INFO("field-of-regard behavior '%s' (avoid looking at obstacles) at %g Hz", voter_.name.c_str(), voter_.rate);
  }

  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
    std::vector<Point2> obstacles;  // odom frame
    if (!cloud_.process(*msg, &obstacles)) return;
    std::lock_guard<std::mutex> lock(mutex_);
    memory_->insert(obstacles, msg->header.stamp.toSec());
    last_cloud_ = msg->header.stamp;
  }

  void onTimer(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    if (last_cloud_.isZero() || !vehicle_.hasOdometry()) {
      ++voter_.silent;
      voter_.status = last_cloud_.isZero() ? "no point cloud yet" : "no odometry yet";
      return;
    }
    const Pose2D pose = vehicle_.pose();
    memory_->prune(now.toSec(), pose.x, pose.y);
    memory_->points(&odom_points_);
    base_points_.resize(odom_points_.size());
    for (std::size_t i = 0; i < odom_points_.size(); ++i) {
      double x, y;
      toLocal(pose, odom_points_[i].x, odom_points_[i].y, &x, &y);
      base_points_[i] = {static_cast<float>(x), static_cast<float>(y)};
    }
    last_curvature_ = vehicle_.curvature();
    impassableObstacles(p_, last_curvature_, base_points_, &selected_);
    chosen_.clear();
    for (std::size_t i : selected_) chosen_.push_back(odom_points_[i]);
    const VotePatch patch = pointPatch(chosen_, p_.cell, static_cast<float>(-p_.vote), p_.max_cells);
    damn_msgs::GroundVotes msg;
    msg.header.stamp = now;
    msg.header.frame_id = cloud_.frame();
    msg.behavior = voter_.name;
    msg.clear = true;  // the whole opinion each time (an empty one withdraws earlier votes)
    if (patch.width > 0) {
      msg.patch_resolution = static_cast<float>(patch.resolution);
      msg.patch_origin.x = patch.origin_x;
      msg.patch_origin.y = patch.origin_y;
      msg.patch_width = patch.width;
      msg.patch_height = patch.height;
      msg.patch_votes = patch.votes;
    }
    last_voted_ = patch.voted;
    voter_.pub.publish(msg);
    ++voter_.published;
    voter_.status = "";
  }

  std::mutex mutex_;
  GroundVoter voter_;
  AvoidObstaclesParams p_;
  ObstacleMemoryParams memory_params_;
  CloudObstacles cloud_;  // only touched by onCloud after start
  std::unique_ptr<ObstacleMemory> memory_;
  VehicleState vehicle_;
  ros::Subscriber cloud_sub_;
  ros::Time last_cloud_;
  std::vector<Point2> odom_points_, base_points_, chosen_;
  std::vector<std::size_t> selected_;
  std::size_t last_voted_ = 0;
  double last_curvature_ = 0.0;
  ros::Timer timer_, diag_timer_;
};

}  // namespace damn_behaviors

PLUGINLIB_EXPORT_CLASS(damn_behaviors::LookAtGoalNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(damn_behaviors::AvoidLookingAtObstaclesNodelet, nodelet::Nodelet)
