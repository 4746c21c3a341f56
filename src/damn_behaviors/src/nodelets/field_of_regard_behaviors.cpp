// Field-of-regard behaviors (paper, sec. 2.1, Figure 3): they vote on the ground the pan/tilt
// cameras should look at, as damn_msgs/GroundVotes on damn/field_of_regard/ground_votes, for
// the field-of-regard arbiter (damn_arbiter/FieldOfRegardArbiter). Cores:
// field_of_regard_votes.h.
//   damn_behaviors/LookAtGoal: a disc around the current goal (or ahead towards it).
//   damn_behaviors/AvoidLookingAtObstacles: negative votes on the remembered obstacle cells on
//     the commanded arc, which make the direction of travel impassable.
//   damn_behaviors/LookAtFrontier: positive votes on unmapped cells next to mapped ones ahead
//     (the coverage grid camera/coverage of damn_behaviors/CameraCoverage).
//   damn_behaviors/LookAlongArc: a positive strip along the arc the turn arbiter chooses
//     (damn/turn/state).
// Every message restates the behavior's whole opinion (clear: true).
#include <damn_msgs/ArbiterState.h>
#include <damn_msgs/GroundVotes.h>
#include <nav_msgs/OccupancyGrid.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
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
#include "damn_behaviors/coverage_grid.h"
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

// ---------------------------------------------------------------------------------------
// Shared by the two nodelets below: odometry, the voter, the diagnostics and a timer.
class TimedGroundVoter : public nodelet::Nodelet {
 protected:
  // Reads ~name, ~rate and the subclass's parameters (readParams), subscribes, starts.
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      voter_.init(nh, pnh, getName());
      damn_arbiter::readParam(pnh, "odom_frame", &odom_frame_);
      if (odom_frame_.empty()) damn_arbiter::failParam("odom_frame", "must not be empty");
      readParams(pnh);
    } catch (const std::exception& e) {
      NODELET_FATAL("behavior '%s' cannot start: %s", voter_.name.c_str(), e.what());
      throw;
    }
    vehicle_.subscribe(nh, &mutex_, [this](const std::string& s, const std::string& r) { report(s, r); });
    subscribe(nh);
    voter_.updater = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
    voter_.updater->setHardwareID("damn_behavior_" + voter_.name);
    voter_.updater->add("behavior " + voter_.name, [this](diagnostic_updater::DiagnosticStatusWrapper& stat) {
      std::lock_guard<std::mutex> lock(mutex_);
      voter_.diagnose(stat);
      diagnose(stat);
    });
    timer_ = nh.createTimer(ros::Duration(1.0 / voter_.rate), &TimedGroundVoter::onTimer, this);
    diag_timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { voter_.updater->update(); });
    NODELET_INFO("field-of-regard behavior '%s' (%s) at %g Hz", voter_.name.c_str(), kind(), voter_.rate);
  }
  virtual const char* kind() const = 0;
  virtual void readParams(const ros::NodeHandle& pnh) = 0;
  virtual void subscribe(ros::NodeHandle& nh) = 0;
  // With the mutex held: fill msg (frame, polygons/patch); false = nothing to say now
  // (status says why).
  virtual bool vote(const ros::Time& now, damn_msgs::GroundVotes* msg, std::string* status) = 0;
  virtual void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) = 0;

  // Call with the mutex held.
  void report(const std::string& source, const std::string& reason) {
    if (voter_.report(source, reason))
      NODELET_WARN("behavior '%s' ignored input from %s: %s", voter_.name.c_str(), source.c_str(), reason.c_str());
  }

  void onTimer(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    damn_msgs::GroundVotes msg;
    msg.header.stamp = now;
    msg.header.frame_id = odom_frame_;
    msg.behavior = voter_.name;
    msg.clear = true;  // the whole opinion each time
    std::string status;
    if (!vehicle_.hasOdometry()) status = "no odometry yet";
    else if (vote(now, &msg, &status)) {
      voter_.pub.publish(msg);
      ++voter_.published;
      voter_.status = "";
      had_vote_ = true;
      return;
    }
    // Nothing to say: withdraw earlier votes once, then stay silent.
    ++voter_.silent;
    voter_.status = status;
    if (had_vote_) {
      damn_msgs::GroundVotes empty;
      empty.header = msg.header;
      empty.behavior = voter_.name;
      empty.clear = true;
      voter_.pub.publish(empty);
    }
    had_vote_ = false;
  }

  std::mutex mutex_;
  GroundVoter voter_;
  VehicleState vehicle_;
  std::string odom_frame_ = "odom";
  bool had_vote_ = false;
  ros::Timer timer_, diag_timer_;
};

// ---------------------------------------------------------------------------------------
class LookAtFrontierNodelet : public TimedGroundVoter {
  const char* kind() const override { return "look at the frontier"; }
  void readParams(const ros::NodeHandle& pnh) override {
    using damn_arbiter::readParam;
    readParam(pnh, "min_distance", &p_.min_distance);
    readParam(pnh, "max_distance", &p_.max_distance);
    readParam(pnh, "max_bearing", &p_.max_bearing);
    readParam(pnh, "band", &p_.band);
    readParam(pnh, "cell", &p_.cell);
    readParam(pnh, "vote", &p_.vote);
    readParam(pnh, "max_cells", &p_.max_cells);
    readParam(pnh, "coverage_timeout", &coverage_timeout_);
    const std::string err = p_.check();
    if (!err.empty()) throw std::runtime_error("~" + err);
    if (!(coverage_timeout_ > 0)) damn_arbiter::failParam("coverage_timeout", "must be > 0 s");
  }
  void subscribe(ros::NodeHandle& nh) override {
    coverage_sub_ = nh.subscribe("camera/coverage", 2, &LookAtFrontierNodelet::onCoverage, this);
  }

  void onCoverage(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& info = msg->info;
    const std::string frame = msg->header.frame_id.empty() ? odom_frame_ : msg->header.frame_id;
    if (frame != odom_frame_) return report("camera/coverage", "frame '" + frame + "' is not ~odom_frame '" + odom_frame_ + "'");
    if (!(info.resolution > 0) || !std::isfinite(info.resolution) || !std::isfinite(info.origin.position.x) ||
        !std::isfinite(info.origin.position.y))
      return report("camera/coverage", "resolution must be > 0 and the origin finite");
    if (msg->data.size() != static_cast<std::size_t>(info.width) * info.height)
      return report("camera/coverage", "data size != width * height");
    const double q = info.origin.orientation.z * info.origin.orientation.z + info.origin.orientation.x * info.origin.orientation.x +
                     info.origin.orientation.y * info.origin.orientation.y;
    if (q > 1e-9) return report("camera/coverage", "the grid must not be rotated");
    view_.origin_x = info.origin.position.x;
    view_.origin_y = info.origin.position.y;
    view_.resolution = info.resolution;
    view_.width = info.width;
    view_.height = info.height;
    view_.mapped.resize(msg->data.size());
    for (std::size_t i = 0; i < msg->data.size(); ++i) view_.mapped[i] = msg->data[i] >= 0 ? 1 : 0;
    coverage_stamp_ = msg->header.stamp.isZero() ? ros::Time::now() : msg->header.stamp;
    ++coverages_;
  }

  bool vote(const ros::Time& now, damn_msgs::GroundVotes* msg, std::string* status) override {
    if (coverage_stamp_.isZero()) {
      *status = "no coverage grid yet";
      return false;
    }
    if ((now - coverage_stamp_).toSec() > coverage_timeout_) {
      *status = "coverage grid older than coverage_timeout";
      return false;
    }
    frontierCells(p_, view_, vehicle_.pose(), &cells_);
    last_cells_ = cells_.size();
    const VotePatch patch = pointPatch(cells_, p_.cell, static_cast<float>(p_.vote), p_.max_cells);
    if (patch.width > 0) {
      msg->patch_resolution = static_cast<float>(patch.resolution);
      msg->patch_origin.x = patch.origin_x;
      msg->patch_origin.y = patch.origin_y;
      msg->patch_width = patch.width;
      msg->patch_height = patch.height;
      msg->patch_votes = patch.votes;
    }
    return true;  // an empty patch withdraws earlier votes: no frontier ahead
  }
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) override {
    stat.add("coverage grids received", coverages_);
    stat.add("frontier cells voted", last_cells_);
  }

  FrontierParams p_;
  double coverage_timeout_ = 2.0;
  ros::Subscriber coverage_sub_;
  CoverageView view_;
  ros::Time coverage_stamp_;
  std::vector<Point2> cells_;
  std::size_t last_cells_ = 0;
  std::uint64_t coverages_ = 0;
};

// ---------------------------------------------------------------------------------------
class LookAlongArcNodelet : public TimedGroundVoter {
  const char* kind() const override { return "look along the chosen arc"; }
  void readParams(const ros::NodeHandle& pnh) override {
    using damn_arbiter::readParam;
    readParam(pnh, "lookahead", &p_.lookahead);
    readParam(pnh, "lookahead_time", &p_.lookahead_time);
    readParam(pnh, "max_lookahead", &p_.max_lookahead);
    readParam(pnh, "min_distance", &p_.min_distance);
    readParam(pnh, "half_width", &p_.half_width);
    readParam(pnh, "vote", &p_.vote);
    readParam(pnh, "segments", &p_.segments);
    readParam(pnh, "state_timeout", &state_timeout_);
    const std::string err = p_.check();
    if (!err.empty()) throw std::runtime_error("~" + err);
    if (!(state_timeout_ > 0)) damn_arbiter::failParam("state_timeout", "must be > 0 s");
  }
  void subscribe(ros::NodeHandle& nh) override {
    state_sub_ = nh.subscribe("damn/turn/state", 2, &LookAlongArcNodelet::onState, this);
  }

  void onState(const damn_msgs::ArbiterState::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!msg->valid) {
      valid_ = false;
      return;
    }
    if (!std::isfinite(msg->command)) return report("damn/turn/state", "command is NaN or Inf");
    curvature_ = msg->command;
    valid_ = true;
    state_stamp_ = msg->header.stamp.isZero() ? ros::Time::now() : msg->header.stamp;
  }

  bool vote(const ros::Time& now, damn_msgs::GroundVotes* msg, std::string* status) override {
    if (state_stamp_.isZero() || !valid_) {
      *status = state_stamp_.isZero() ? "no valid turn arbiter state yet" : "turn arbiter state not valid";
      return false;
    }
    if ((now - state_stamp_).toSec() > state_timeout_) {
      *status = "turn arbiter state older than state_timeout";
      return false;
    }
    damn_msgs::GroundPolygon gp;
    for (const Point2& v : arcStripPolygon(p_, curvature_, vehicle_.speed(), vehicle_.pose()))
      gp.polygon.points.push_back(point32(v));
    gp.vote = static_cast<float>(p_.vote);
    msg->polygons.push_back(gp);
    return true;
  }
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) override {
    stat.addf("chosen curvature (1/m)", "%.4f", curvature_);
  }

  LookAlongArcParams p_;
  double state_timeout_ = 1.0;
  ros::Subscriber state_sub_;
  double curvature_ = 0.0;
  bool valid_ = false;
  ros::Time state_stamp_;
};

// ---------------------------------------------------------------------------------------
// damn_behaviors/CameraCoverage: what the cameras have mapped (coverage_grid.h), from their
// point clouds (any frame, tf to ~odom_frame at the cloud stamp; organized clouds get their
// ground gaps filled), published as nav_msgs/OccupancyGrid camera/coverage (0 = mapped,
// -1 = not mapped) in a window around the vehicle. Not a behavior: the frontier behavior
// and the mapped-area measurements read it.
class CameraCoverageNodelet : public nodelet::Nodelet {
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    using damn_arbiter::failParam;
    using damn_arbiter::readParam;
    name_ = getName().substr(getName().find_last_of('/') + 1);
    try {
      readParam(pnh, "resolution", &p_.resolution);
      readParam(pnh, "ground_height", &p_.ground_height);
      readParam(pnh, "max_gap", &p_.max_gap);
      readParam(pnh, "max_range", &p_.max_range);
      readParam(pnh, "radius", &p_.radius);
      readParam(pnh, "window", &window_);
      readParam(pnh, "publish_rate", &publish_rate_);
      readParam(pnh, "ahead_length", &ahead_length_);
      readParam(pnh, "ahead_half_width", &ahead_half_width_);
      readParam(pnh, "odom_frame", &odom_frame_);
      const std::string err = p_.check();
      if (!err.empty()) throw std::runtime_error("~" + err);
      if (!(window_ > 0 && window_ <= 500)) failParam("window", "must be in (0, 500] m");
      if (!(publish_rate_ > 0 && publish_rate_ <= 50)) failParam("publish_rate", "must be in (0, 50] Hz");
      if (!(ahead_length_ > 0)) failParam("ahead_length", "must be > 0 m");
      if (!(ahead_half_width_ > 0)) failParam("ahead_half_width", "must be > 0 m");
      if (odom_frame_.empty()) failParam("odom_frame", "must not be empty");
    } catch (const std::exception& e) {
      NODELET_FATAL("camera coverage '%s' cannot start: %s", name_.c_str(), e.what());
      throw;
    }
    grid_ = std::make_unique<CoverageGrid>(p_);
    tf_ = std::make_unique<tf2_ros::Buffer>();
    listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_, nh);
    vehicle_.subscribe(nh, &mutex_, [this](const std::string& s, const std::string& r) { report(s, r); });
    pub_ = nh.advertise<nav_msgs::OccupancyGrid>("camera/coverage", 2);
    cloud_sub_ = nh.subscribe("points", 2, &CameraCoverageNodelet::onCloud, this);
    updater_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
    updater_->setHardwareID("damn_camera_coverage");
    updater_->add("camera coverage " + name_, [this](diagnostic_updater::DiagnosticStatusWrapper& stat) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (clouds_ == 0) stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no cloud yet");
      else stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "mapping");
      stat.add("clouds", clouds_);
      stat.addf("mapped area (m^2)", "%.1f", grid_->area());
      stat.addf("mapped area ahead (m^2)", "%.1f", ahead_);
      for (const auto& b : bad_) stat.add("bad input " + b.first, b.second);
    });
    timer_ = nh.createTimer(ros::Duration(1.0 / publish_rate_), &CameraCoverageNodelet::onTimer, this);
    diag_timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { updater_->update(); });
    NODELET_INFO("camera coverage '%s': %g m cells, %g m window at %g Hz", name_.c_str(), p_.resolution, window_, publish_rate_);
  }

  // Call with the mutex held.
  void report(const std::string& source, const std::string& reason) {
    ++bad_[source + ": " + reason];
    NODELET_WARN_THROTTLE(1.0, "camera coverage '%s' ignored input from %s: %s", name_.c_str(), source.c_str(), reason.c_str());
  }

  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
    const std::string bad = CloudObstacles::malformed(*msg);
    if (!bad.empty()) {
      std::lock_guard<std::mutex> lock(mutex_);
      return report("points", "malformed PointCloud2: " + bad);
    }
    tf2::Transform odom_from_cloud;
    try {
      tf2::fromMsg(tf_->lookupTransform(odom_frame_, msg->header.frame_id, msg->header.stamp, ros::Duration(0.1)).transform,
                   odom_from_cloud);
    } catch (const tf2::TransformException& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      return report("tf", e.what());
    }
    points_.clear();
    points_.reserve(static_cast<std::size_t>(msg->width) * msg->height);
    sensor_msgs::PointCloud2ConstIterator<float> x(*msg, "x"), y(*msg, "y"), z(*msg, "z");
    for (; x != x.end(); ++x, ++y, ++z) {
      if (!std::isfinite(*x) || !std::isfinite(*y) || !std::isfinite(*z)) {
        points_.push_back({NAN, NAN, NAN});
        continue;
      }
      const tf2::Vector3 o = odom_from_cloud * tf2::Vector3(*x, *y, *z);
      points_.push_back({static_cast<float>(o.x()), static_cast<float>(o.y()), static_cast<float>(o.z())});
    }
    const tf2::Vector3 c = odom_from_cloud.getOrigin();
    std::lock_guard<std::mutex> lock(mutex_);
    grid_->insert(points_, msg->width, msg->height, c.x(), c.y());
    ++clouds_;
  }

  void onTimer(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!vehicle_.hasOdometry() || clouds_ == 0) return;
    const Pose2D pose = vehicle_.pose();
    grid_->prune(pose.x, pose.y);
    ahead_ = grid_->areaAhead(pose, ahead_length_, ahead_half_width_);
    const CoverageView v = grid_->view(pose.x, pose.y, window_);
    nav_msgs::OccupancyGrid g;
    g.header.stamp = ros::Time::now();
    g.header.frame_id = odom_frame_;
    g.info.map_load_time = g.header.stamp;
    g.info.resolution = static_cast<float>(v.resolution);
    g.info.width = v.width;
    g.info.height = v.height;
    g.info.origin.position.x = v.origin_x;
    g.info.origin.position.y = v.origin_y;
    g.info.origin.orientation.w = 1.0;
    g.data.resize(v.mapped.size());
    for (std::size_t i = 0; i < v.mapped.size(); ++i) g.data[i] = v.mapped[i] ? 0 : -1;
    pub_.publish(g);
  }

  std::string name_;
  std::mutex mutex_;
  CoverageParams p_;
  double window_ = 50.0, publish_rate_ = 2.0, ahead_length_ = 20.0, ahead_half_width_ = 10.0, ahead_ = 0.0;
  std::string odom_frame_ = "odom";
  std::unique_ptr<CoverageGrid> grid_;
  std::unique_ptr<tf2_ros::Buffer> tf_;
  std::unique_ptr<tf2_ros::TransformListener> listener_;
  VehicleState vehicle_;
  ros::Publisher pub_;
  ros::Subscriber cloud_sub_;
  std::vector<Point3> points_;  // only touched by onCloud (one subscriber)
  std::uint64_t clouds_ = 0;
  std::map<std::string, std::uint64_t> bad_;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  ros::Timer timer_, diag_timer_;
};

}  // namespace damn_behaviors

PLUGINLIB_EXPORT_CLASS(damn_behaviors::LookAtGoalNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(damn_behaviors::AvoidLookingAtObstaclesNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(damn_behaviors::LookAtFrontierNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(damn_behaviors::LookAlongArcNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(damn_behaviors::CameraCoverageNodelet, nodelet::Nodelet)
