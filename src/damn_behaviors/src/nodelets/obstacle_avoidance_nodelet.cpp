// damn_behaviors/ObstacleAvoidance (paper, sec. 2.2, Figure 4): obstacle points from any
// PointCloud2 (via tf2), ground removed, remembered in the odom frame as the vehicle
// moves; each cycle every candidate arc is evaluated for free distance and voted on
// (core: obstacle_memory.h, arc_evaluator.h, obstacle_votes.h).
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl_conversions/pcl_conversions.h>
#include <pluginlib/class_list_macros.hpp>
#include <sensor_msgs/PointCloud2.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "damn_arbiter/ros_params.h"
#include "damn_behaviors/arc_evaluator.h"
#include "damn_behaviors/behavior.h"
#include "damn_behaviors/ground_filter.h"
#include "damn_behaviors/obstacle_memory.h"
#include "damn_behaviors/obstacle_votes.h"
#include "damn_behaviors/vehicle_state.h"

namespace damn_behaviors {

// Parameters of the point cloud front end (ground model: ground_filter.h).
struct CloudFilterParams {
  double max_range = 40.0;         // m from base_link; farther points are ignored
  double voxel = 0.1;              // m, voxel filter leaf size (0 = off)
  double ransac_threshold = 0.15;  // m, plane inlier distance for ground: plane (RANSAC fit)
};

class ObstacleAvoidanceNodelet : public Behavior {
  void setup(ros::NodeHandle& nh, ros::NodeHandle& pnh) override {
    using damn_arbiter::failParam;
    using damn_arbiter::readParam;
    readParam(pnh, "half_width", &arc_.half_width);
    readParam(pnh, "front", &arc_.front);
    readParam(pnh, "rear", &arc_.rear);
    readParam(pnh, "margin", &arc_.margin);
    readParam(pnh, "horizon", &arc_.horizon);
    readParam(pnh, "step", &arc_.step);
    readParam(pnh, "resolution", &arc_.resolution);
    readParam(pnh, "decel", &votes_.decel);
    readParam(pnh, "min_distance", &votes_.min_distance);
    votes_.horizon = arc_.horizon;
    readParam(pnh, "memory/resolution", &memory_params_.resolution);
    readParam(pnh, "memory/max_age", &memory_params_.max_age);
    readParam(pnh, "memory/radius", &memory_params_.radius);
    readParam(pnh, "ground", &ground_.model);
    readParam(pnh, "min_height", &ground_.min_height);
    readParam(pnh, "max_height", &ground_.max_height);
    readParam(pnh, "ground_cell", &ground_.cell);
    readParam(pnh, "max_range", &filter_.max_range);
    readParam(pnh, "voxel", &filter_.voxel);
    readParam(pnh, "ransac_threshold", &filter_.ransac_threshold);
    readParam(pnh, "odom_frame", &odom_frame_);
    readParam(pnh, "base_frame", &base_frame_);
    if (filter_.voxel < 0) failParam("voxel", "must be >= 0 m");
    if (!(memory_params_.resolution > 0)) failParam("memory/resolution", "must be > 0 m");
    if (memory_params_.max_age < 0) failParam("memory/max_age", "must be >= 0 s");
    for (const std::string& err : {arc_.check(), votes_.check(), ground_.check()})
      if (!err.empty()) throw std::runtime_error("~" + err);

    turn_ = &addSpace("turn", -0.2, 0.2, 81);
    speed_ = &addSpace("speed", 0.0, 5.0, 51);
    arc_.max_curvature = std::max(std::abs(turn_->min), std::abs(turn_->max));
    evaluator_ = std::make_unique<ArcEvaluator>(arc_);
    memory_ = std::make_unique<ObstacleMemory>(memory_params_);
    tf_ = std::make_unique<tf2_ros::Buffer>();
    listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_, nh);
    vehicle_.subscribe(nh, &mutex(), [this](const std::string& s, const std::string& r) { reportBadInput(s, r); });
    cloud_sub_ = nh.subscribe("points", 2, &ObstacleAvoidanceNodelet::onCloud, this);
  }

  bool lookup(const std::string& target, const std::string& source, const ros::Time& t, tf2::Transform* out) {
    try {
      tf2::fromMsg(tf_->lookupTransform(target, source, t, ros::Duration(0.1)).transform, *out);
      return true;
    } catch (const tf2::TransformException& e) {
      std::lock_guard<std::mutex> lock(mutex());
      reportBadInput("tf", e.what());
      return false;
    }
  }

  // A malformed cloud (data shorter than its header claims) would make the conversion
  // read past the buffer: reject it before touching the data.
  static std::string malformed(const sensor_msgs::PointCloud2& c) {
    if (c.point_step == 0 && c.width * c.height > 0) return "point_step is 0";
    if (static_cast<std::uint64_t>(c.row_step) < static_cast<std::uint64_t>(c.width) * c.point_step) return "row_step < width * point_step";
    if (c.data.size() < static_cast<std::uint64_t>(c.row_step) * c.height) return "data shorter than row_step * height";
    for (const char* f : {"x", "y", "z"}) {
      bool found = false;
      for (const auto& field : c.fields)
        if (field.name == f) found = field.datatype == sensor_msgs::PointField::FLOAT32 && field.offset + 4 <= c.point_step;
      if (!found) return std::string("no float32 field '") + f + "'";
    }
    return "";
  }

  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
    const std::string bad = malformed(*msg);
    if (!bad.empty()) {
      std::lock_guard<std::mutex> lock(mutex());
      return reportBadInput("points", "malformed PointCloud2: " + bad);
    }
    const auto t0 = std::chrono::steady_clock::now();
    tf2::Transform base_from_cloud, odom_from_base;
    if (!lookup(base_frame_, msg->header.frame_id, msg->header.stamp, &base_from_cloud) ||
        !lookup(odom_frame_, base_frame_, msg->header.stamp, &odom_from_base))
      return;
    pcl::PointCloud<pcl::PointXYZ> cloud;
    try {
      pcl::fromROSMsg(*msg, cloud);
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex());
      return reportBadInput("points", std::string("not an x, y, z cloud: ") + e.what());
    }
    // Into base_link; NaN points are "no return" and are skipped, not errors.
    pcl::PointCloud<pcl::PointXYZ>::Ptr base(new pcl::PointCloud<pcl::PointXYZ>);
    base->reserve(cloud.size());
    const double r2 = filter_.max_range * filter_.max_range;
    for (const auto& p : cloud) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
      const tf2::Vector3 b = base_from_cloud * tf2::Vector3(p.x, p.y, p.z);
      if (b.x() * b.x() + b.y() * b.y() > r2) continue;
      base->push_back(pcl::PointXYZ(static_cast<float>(b.x()), static_cast<float>(b.y()), static_cast<float>(b.z())));
    }
    if (filter_.voxel > 0 && !base->empty()) {
      pcl::VoxelGrid<pcl::PointXYZ> grid;
      const float leaf = static_cast<float>(filter_.voxel);
      grid.setLeafSize(leaf, leaf, leaf);
      grid.setInputCloud(base);
      pcl::PointCloud<pcl::PointXYZ>::Ptr filtered(new pcl::PointCloud<pcl::PointXYZ>);
      grid.filter(*filtered);
      base = filtered;
    }
    double plane[4] = {0, 0, 1, 0};  // z = 0: base_link is on the ground (REP 105)
    if (ground_.model == "plane" && base->size() > 100) fitGround(base, plane);
    points3_.clear();
    for (const auto& p : *base) points3_.push_back({p.x, p.y, p.z});
    obstaclePoints(ground_, points3_, plane, &obstacles3_);
    std::vector<Point2> obstacles;
    obstacles.reserve(obstacles3_.size());
    for (const Point3& p : obstacles3_) {
      const tf2::Vector3 o = odom_from_base * tf2::Vector3(p.x, p.y, p.z);
      obstacles.push_back({static_cast<float>(o.x()), static_cast<float>(o.y())});
    }
    std::lock_guard<std::mutex> lock(mutex());
    memory_->insert(obstacles, msg->header.stamp.toSec());
    last_cloud_ = msg->header.stamp;
    last_obstacles_ = obstacles.size();
    cloud_ms_sum_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ++clouds_;
  }

  // Plane a x + b y + c z + d = 0 with (a, b, c) a unit normal pointing up.
  void fitGround(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, double plane[4]) {
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setAxis(Eigen::Vector3f(0, 0, 1));
    seg.setEpsAngle(0.35);
    seg.setDistanceThreshold(filter_.ransac_threshold);
    seg.setMaxIterations(100);
    seg.setInputCloud(cloud);
    pcl::ModelCoefficients coeff;
    pcl::PointIndices inliers;
    seg.segment(inliers, coeff);
    if (coeff.values.size() != 4 || inliers.indices.size() < 50) return;
    const double sign = coeff.values[2] < 0 ? -1.0 : 1.0;
    for (int i = 0; i < 4; ++i) plane[i] = sign * coeff.values[static_cast<std::size_t>(i)];
  }

  bool vote(const ros::Time& now) override {
    if (last_cloud_.isZero() || !vehicle_.hasOdometry()) return false;
    const Pose2D& pose = vehicle_.pose();
    memory_->prune(now.toSec(), pose.x, pose.y);
    memory_->points(&odom_points_);
    base_points_.resize(odom_points_.size());
    for (std::size_t i = 0; i < odom_points_.size(); ++i) {
      double x, y;
      toLocal(pose, odom_points_[i].x, odom_points_[i].y, &x, &y);
      base_points_[i] = {static_cast<float>(x), static_cast<float>(y)};
    }
    const auto t0 = std::chrono::steady_clock::now();
    evaluator_->setObstacles(base_points_);
    evaluator_->freeDistances(turn_->values, &free_);
    eval_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    turnVotes(votes_, free_, vehicle_.speed(), &turn_->votes);
    // Speed: the free distance of the arc being driven (the commanded curvature).
    const double k = vehicle_.curvature();
    const auto nearest = std::min_element(turn_->values.begin(), turn_->values.end(),
                                          [k](double x, double y) { return std::abs(x - k) < std::abs(y - k); });
    safe_speed_ = safeSpeed(votes_, free_[static_cast<std::size_t>(nearest - turn_->values.begin())]);
    speedVotes(speed_->values, safe_speed_, &speed_->votes);
    return true;
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) override {
    stat.add("remembered obstacle cells", memory_->size());
    stat.add("obstacle points in last cloud", last_obstacles_);
    stat.addf("arc evaluation (ms)", "%.2f", eval_ms_);
    stat.addf("safe speed on current arc (m/s)", "%.2f", safe_speed_);
    stat.addf("cloud processing mean (ms)", "%.2f", clouds_ ? cloud_ms_sum_ / clouds_ : 0.0);
    stat.add("clouds processed", clouds_total_ += clouds_);
    clouds_ = 0;
    cloud_ms_sum_ = 0.0;
  }

  ArcEvaluatorParams arc_;
  ObstacleVoteParams votes_;
  ObstacleMemoryParams memory_params_;
  CloudFilterParams filter_;
  GroundFilterParams ground_;
  std::vector<Point3> points3_, obstacles3_;  // only touched by onCloud (one subscriber thread)
  std::string odom_frame_ = "odom", base_frame_ = "base_link";
  Space *turn_ = nullptr, *speed_ = nullptr;
  std::unique_ptr<ArcEvaluator> evaluator_;
  std::unique_ptr<ObstacleMemory> memory_;
  std::unique_ptr<tf2_ros::Buffer> tf_;
  std::unique_ptr<tf2_ros::TransformListener> listener_;
  VehicleState vehicle_;
  ros::Subscriber cloud_sub_;
  ros::Time last_cloud_;
  std::size_t last_obstacles_ = 0;
  std::vector<Point2> odom_points_, base_points_;
  std::vector<double> free_;
  double eval_ms_ = 0.0, safe_speed_ = 0.0, cloud_ms_sum_ = 0.0;
  std::uint64_t clouds_ = 0, clouds_total_ = 0;
};

}  // namespace damn_behaviors

PLUGINLIB_EXPORT_CLASS(damn_behaviors::ObstacleAvoidanceNodelet, nodelet::Nodelet)
