#include "damn_sim/lidar.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

namespace damn_sim
{
namespace
{
uint64_t splitmix64(uint64_t x)
{
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Standard normal sample that depends only on the key (Box-Muller on two hashed uniforms).
double gaussian(uint64_t key)
{
  const uint64_t a = splitmix64(key), b = splitmix64(a);
  const double u1 = ((a >> 11) + 1.0) * (1.0 / 9007199254740993.0);  // (0, 1]
  const double u2 = (b >> 11) * (1.0 / 9007199254740992.0);          // [0, 1)
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

// Ray/box slab test: entry and exit fractions of from + t (to - from), t in [0, 1].
bool segmentHitsBox(const btVector3& from, const btVector3& dir, const btVector3& lo, const btVector3& hi, int dims)
{
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < dims; ++k)
  {
    const double d = dir[k];
    if (std::abs(d) < 1e-12)
    {
      if (from[k] < lo[k] || from[k] > hi[k])
        return false;
      continue;
    }
    double a = (lo[k] - from[k]) / d, b = (hi[k] - from[k]) / d;
    if (a > b)
      std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1)
      return false;
  }
  return true;
}
}  // namespace

Lidar::Lidar(const LidarParams& params, unsigned int seed) : params_(params), seed_(seed)
{
  params_.validate();
  for (int b = 0; b < params_.beams; ++b)
  {
    const double e = params_.beams == 1 ? params_.min_elevation :
                                          params_.min_elevation + (params_.max_elevation - params_.min_elevation) * b / (params_.beams - 1);
    elev_cos_.push_back(std::cos(e * M_PI / 180.0));
    elev_sin_.push_back(std::sin(e * M_PI / 180.0));
  }
  for (int a = 0; a < params_.azimuth_samples; ++a)
  {
    const double az = 2.0 * M_PI * a / params_.azimuth_samples;
    az_cos_.push_back(std::cos(az));
    az_sin_.push_back(std::sin(az));
  }
}

void Lidar::sweep(const btCollisionWorld& world, const btTransform& sensor, int mask, std::vector<LidarPoint>& out)
{
  out.clear();
  std::vector<Target> targets;
  const btCollisionObjectArray& objs = world.getCollisionObjectArray();
  for (int i = 0; i < objs.size(); ++i)
  {
    const btCollisionObject* o = objs[i];
    const btBroadphaseProxy* proxy = o->getBroadphaseHandle();
    if (!proxy || !(proxy->m_collisionFilterGroup & mask))
      continue;
    Target t{ o, {}, {} };
    o->getCollisionShape()->getAabb(o->getWorldTransform(), t.aabb_min, t.aabb_max);
    targets.push_back(t);
  }
  const int threads = std::min(params_.threads, params_.azimuth_samples);
  if (threads <= 1)
  {
    castColumns(targets, sensor, 0, params_.azimuth_samples, out);
  }
  else
  {
    std::vector<std::vector<LidarPoint>> parts(threads);
    std::vector<std::thread> pool;
    const int n = params_.azimuth_samples;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] { castColumns(targets, sensor, n * t / threads, n * (t + 1) / threads, parts[t]); });
    for (auto& th : pool)
      th.join();
    for (auto& p : parts)
      out.insert(out.end(), p.begin(), p.end());
  }
  ++sweep_;
}

void Lidar::castColumns(const std::vector<Target>& targets, const btTransform& sensor, int first, int last,
                        std::vector<LidarPoint>& out) const
{
  const btVector3 origin = sensor.getOrigin();
  const btMatrix3x3& basis = sensor.getBasis();
  const btTransform inv = sensor.inverse();
  const double range = params_.max_range;
  std::vector<const Target*> column;
  btTransform from_t, to_t;
  from_t.setIdentity();
  to_t.setIdentity();
  from_t.setOrigin(origin);
  for (int a = first; a < last; ++a)
  {
    // Cull per column with the horizontal extent of its fan of rays (2-D slab test), then
    // per ray with the full 3-D test.
    const btVector3 horiz = basis * btVector3(az_cos_[a], az_sin_[a], 0) * range;
    column.clear();
    for (const Target& t : targets)
    {
      // A ray's horizontal projection is at most `range` long; use the sensor-frame
      // horizontal direction mapped to the world (exact for a level sensor, padded below).
      btVector3 lo = t.aabb_min, hi = t.aabb_max;
      const double pad = range * (1.0 - std::abs(basis[2][2]));  // tilt margin
      lo -= btVector3(pad, pad, 0);
      hi += btVector3(pad, pad, 0);
      if (segmentHitsBox(origin, horiz, lo, hi, 2))
        column.push_back(&t);
    }
    if (column.empty())
      continue;
    for (int b = 0; b < params_.beams; ++b)
    {
      const btVector3 dir_local(elev_cos_[b] * az_cos_[a], elev_cos_[b] * az_sin_[a], elev_sin_[b]);
      const btVector3 dir = basis * dir_local;
      const btVector3 to = origin + dir * range;
      to_t.setOrigin(to);
      btCollisionWorld::ClosestRayResultCallback cb(origin, to);
      for (const Target* t : column)
      {
        if (!segmentHitsBox(origin, dir * range, t->aabb_min, t->aabb_max, 3))
          continue;
        btCollisionWorld::rayTestSingle(from_t, to_t, const_cast<btCollisionObject*>(t->object),
                                        t->object->getCollisionShape(), t->object->getWorldTransform(), cb);
      }
      if (!cb.hasHit())
        continue;
      double r = cb.m_closestHitFraction * range;
      if (params_.noise_stddev > 0)
      {
        const uint64_t key = (uint64_t(seed_) << 40) ^ (sweep_ << 20) ^ (uint64_t(a) * uint64_t(params_.beams) + b);
        r += params_.noise_stddev * gaussian(splitmix64(key));
      }
      if (r < params_.min_range || r > range)
        continue;
      const btVector3 p = dir_local * r;  // lidar frame
      btVector3 n = cb.m_hitNormalWorld;
      const double len = n.length();
      const float intensity = len > 0 ? float(std::abs(n.dot(dir)) / len) : 1.0f;
      out.push_back(LidarPoint{ float(p.x()), float(p.y()), float(p.z()), intensity, uint16_t(b) });
    }
  }
  (void)inv;
}

}  // namespace damn_sim
