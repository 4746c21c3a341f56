// damn_behaviors/Geofence: keeps the vehicle inside its operating area. The area's boundary
// (a polygon in the map frame, from ~polygon or a latched geometry_msgs/PolygonStamped on
// `geofence`) is treated as a wall no sensor sees: its points go through the same arc
// evaluation, turn and speed votes and backing up as obstacle avoidance's (arc_voter.h).
#include <geometry_msgs/PolygonStamped.h>
#include <pluginlib/class_list_macros.hpp>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>

#include "damn_arbiter/ros_params.h"
#include "damn_behaviors/arc_params_ros.h"
#include "damn_behaviors/arc_voter.h"
#include "damn_behaviors/behavior.h"
#include "damn_behaviors/point_list_param.h"
#include "damn_behaviors/vehicle_state.h"

namespace damn_behaviors {

class GeofenceNodelet : public Behavior {
  void setup(ros::NodeHandle& nh, ros::NodeHandle& pnh) override {
    using damn_arbiter::failParam;
    using damn_arbiter::readParam;
    readArcVoteParams(pnh, &arc_, &votes_, &back_up_);
    readParam(pnh, "spacing", &spacing_);
    readParam(pnh, "map_frame", &map_frame_);
    readParam(pnh, "base_frame", &base_frame_);
    if (!(spacing_ > 0.01)) failParam("spacing", "must be > 0.01 m");
    std::vector<std::array<double, 2>> points;
    if (readPointList(pnh, "polygon", &points)) {
      if (points.size() < 3) failParam("polygon", "must be at least 3 [x, y] points in the map frame");
      std::vector<Point2> polygon;
      for (const auto& p : points) polygon.push_back({static_cast<float>(p[0]), static_cast<float>(p[1])});
      setBoundary(polygon);
    }
    turn_ = &addSpace("turn", -0.2, 0.2, 81);
    speed_ = &addSpace("speed", -1.0, 5.0, 61);
    arc_.max_curvature = std::max(std::abs(turn_->min), std::abs(turn_->max));
    voter_ = std::make_unique<ArcVoter>(arc_, votes_, back_up_);
    tf_ = std::make_unique<tf2_ros::Buffer>();
    listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_, nh);
    vehicle_.subscribe(nh, &mutex(), [this](const std::string& s, const std::string& r) { reportBadInput(s, r); });
    sub_ = nh.subscribe("geofence", 1, &GeofenceNodelet::onPolygon, this);
  }

  // Boundary points every `spacing_` m along the closed polygon.
  void setBoundary(const std::vector<Point2>& polygon) {
    boundary_.clear();
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Point2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
      const double length = std::hypot(b.x - a.x, b.y - a.y);
      const int n = std::max(1, static_cast<int>(std::ceil(length / spacing_)));
      for (int k = 0; k < n; ++k)
        boundary_.push_back({static_cast<float>(a.x + (b.x - a.x) * k / n), static_cast<float>(a.y + (b.y - a.y) * k / n)});
    }
  }

  void onPolygon(const geometry_msgs::PolygonStamped::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex());
    if (!msg->header.frame_id.empty() && msg->header.frame_id != map_frame_)
      return reportBadInput("geofence", "frame '" + msg->header.frame_id + "' is not " + map_frame_);
    if (msg->polygon.points.size() < 3) return reportBadInput("geofence", "fewer than 3 points");
    std::vector<Point2> polygon;
    for (const auto& p : msg->polygon.points) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) return reportBadInput("geofence", "NaN or Inf point");
      polygon.push_back({p.x, p.y});
    }
    setBoundary(polygon);
  }

  bool vote(const ros::Time& now) override {
    if (boundary_.empty()) return false;
    Pose2D pose;
    try {
      const auto t = tf_->lookupTransform(map_frame_, base_frame_, ros::Time(0));
      tf2::Quaternion q;
      tf2::fromMsg(t.transform.rotation, q);
      pose = {t.transform.translation.x, t.transform.translation.y, tf2::getYaw(q)};
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(5.0, "geofence: no %s -> %s transform yet: %s", map_frame_.c_str(), base_frame_.c_str(), e.what());
      return false;
    }
    local_.clear();
    const double reach2 = std::pow(arc_.horizon + arc_.front + 5.0, 2);
    for (const Point2& p : boundary_) {
      double x, y;
      toLocal(pose, p.x, p.y, &x, &y);
      if (x * x + y * y <= reach2) local_.push_back({static_cast<float>(x), static_cast<float>(y)});
    }
    voter_->vote(local_, now.toSec(), pose, vehicle_.speed(), vehicle_.curvature(), vehicle_.measuredCurvature(),
                 turn_->values, speed_->values,
                 &turn_->votes, &speed_->votes);
    return true;
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) override {
    stat.add("boundary points", boundary_.size());
    stat.add("backing up", voter_->backingUp());
    stat.add("back-up manoeuvres", voter_->manoeuvres());
  }

  ArcEvaluatorParams arc_;
  ObstacleVoteParams votes_;
  BackUpParams back_up_;
  double spacing_ = 0.2;  // m between boundary points
  std::string map_frame_ = "map", base_frame_ = "base_link";
  std::vector<Point2> boundary_, local_;
  Space *turn_ = nullptr, *speed_ = nullptr;
  std::unique_ptr<ArcVoter> voter_;
  std::unique_ptr<tf2_ros::Buffer> tf_;
  std::unique_ptr<tf2_ros::TransformListener> listener_;
  VehicleState vehicle_;
  ros::Subscriber sub_;
};

}  // namespace damn_behaviors

PLUGINLIB_EXPORT_CLASS(damn_behaviors::GeofenceNodelet, nodelet::Nodelet)
