#include <cmath>
#include <stdexcept>
#include <string>

#include "damn_sim/camera_params.h"
#include "damn_sim/lidar_params.h"
#include "damn_sim/vehicle_params.h"

namespace damn_sim
{
namespace
{
void require(bool ok, const char* name, const char* reason, double value)
{
  if (!ok)
    throw std::invalid_argument(std::string(name) + ": " + reason + " (got " + std::to_string(value) + ")");
}
#define DAMN_POSITIVE(prefix, f) require(std::isfinite(f) && (f) > 0, prefix #f, "must be a finite number > 0", f)
#define DAMN_NONNEG(prefix, f) require(std::isfinite(f) && (f) >= 0, prefix #f, "must be a finite number >= 0", f)
}  // namespace

void VehicleParams::validate() const
{
  DAMN_POSITIVE("vehicle/", wheelbase);
  DAMN_POSITIVE("vehicle/", track);
  DAMN_POSITIVE("vehicle/", length);
  DAMN_POSITIVE("vehicle/", width);
  DAMN_POSITIVE("vehicle/", height);
  DAMN_NONNEG("vehicle/", ground_clearance);
  DAMN_POSITIVE("vehicle/", com_height);
  DAMN_POSITIVE("vehicle/", mass);
  DAMN_POSITIVE("vehicle/", wheel_radius);
  DAMN_POSITIVE("vehicle/", suspension_rest_length);
  DAMN_POSITIVE("vehicle/", suspension_stiffness);
  DAMN_NONNEG("vehicle/", suspension_compression);
  DAMN_NONNEG("vehicle/", suspension_relaxation);
  DAMN_POSITIVE("vehicle/", max_suspension_travel);
  DAMN_POSITIVE("vehicle/", wheel_friction);
  DAMN_NONNEG("vehicle/", roll_influence);
  require(roll_influence <= 1.0, "vehicle/roll_influence", "must be <= 1", roll_influence);
  DAMN_POSITIVE("vehicle/", max_curvature);
  require(max_curvature * wheelbase < 10.0, "vehicle/max_curvature", "steering angle atan(wheelbase*max_curvature) must stay below 84 deg", max_curvature);
  require(1.0 / max_curvature > track / 2, "vehicle/max_curvature", "turn radius must exceed half the track", max_curvature);
  DAMN_POSITIVE("vehicle/", max_speed);
  DAMN_NONNEG("vehicle/", max_reverse_speed);
  DAMN_POSITIVE("vehicle/", max_steer_rate);
  DAMN_POSITIVE("vehicle/", max_accel);
  DAMN_POSITIVE("vehicle/", max_decel);
  DAMN_NONNEG("vehicle/", speed_kp);
  DAMN_NONNEG("vehicle/", speed_ki);
  DAMN_POSITIVE("vehicle/", command_timeout);
  require(track < width + 1.0, "vehicle/track", "must be at most width + 1 m", track);
}

double VehicleParams::maxSteeringAngle() const
{
  return std::atan(wheelbase * max_curvature);
}

void LidarParams::validate() const
{
  require(beams >= 1 && beams <= 512, "lidar/beams", "must be in [1, 512]", beams);
  require(std::isfinite(min_elevation) && min_elevation >= -90 && min_elevation <= 90, "lidar/min_elevation", "must be in [-90, 90] deg", min_elevation);
  require(std::isfinite(max_elevation) && max_elevation >= min_elevation && max_elevation <= 90, "lidar/max_elevation", "must be in [min_elevation, 90] deg", max_elevation);
  require(beams == 1 || max_elevation > min_elevation, "lidar/max_elevation", "must be > min_elevation when beams > 1", max_elevation);
  require(azimuth_samples >= 1 && azimuth_samples <= 100000, "lidar/azimuth_samples", "must be in [1, 100000]", azimuth_samples);
  DAMN_POSITIVE("lidar/", rate);
  DAMN_NONNEG("lidar/", min_range);
  DAMN_POSITIVE("lidar/", max_range);
  require(max_range > min_range, "lidar/max_range", "must be > min_range", max_range);
  DAMN_NONNEG("lidar/", noise_stddev);
  require(std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && std::isfinite(yaw), "lidar/x,y,z,yaw", "must be finite", x);
  require(threads >= 1 && threads <= 64, "lidar/threads", "must be in [1, 64]", threads);
}

}  // namespace damn_sim

namespace damn_sim
{
void CameraParams::validate() const
{
  require(width >= 1 && width <= 4096, "camera/width", "must be in [1, 4096]", width);
  require(height >= 1 && height <= 4096, "camera/height", "must be in [1, 4096]", height);
  require(std::isfinite(h_fov) && h_fov > 0 && h_fov < 3.0, "camera/h_fov", "must be in (0, 3) rad", h_fov);
  require(std::isfinite(v_fov) && v_fov > 0 && v_fov < 3.0, "camera/v_fov", "must be in (0, 3) rad", v_fov);
  DAMN_POSITIVE("camera/", rate);
  DAMN_NONNEG("camera/", min_range);
  DAMN_POSITIVE("camera/", max_range);
  require(max_range > min_range, "camera/max_range", "must be > min_range", max_range);
  DAMN_NONNEG("camera/", noise_stddev);
  require(std::isfinite(mount_x) && std::isfinite(mount_y) && std::isfinite(mount_height), "camera/mount_x,mount_y,mount_height", "must be finite", mount_x);
  DAMN_POSITIVE("camera/", max_joint_age);
  if (frame.empty())
    throw std::invalid_argument("camera/frame: must not be empty");
  if (pan_joint.empty() || tilt_joint.empty() || pan_joint == tilt_joint)
    throw std::invalid_argument("camera/pan_joint: pan_joint and tilt_joint must be non-empty and differ");
}

}  // namespace damn_sim
