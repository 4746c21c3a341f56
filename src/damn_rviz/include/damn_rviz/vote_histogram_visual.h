#pragma once
// The OGRE objects of one VoteHistogram: the fan (line list), the bars (triangle list), the
// command arc (billboard line) and its label. It uploads a HistogramScene; it never sees a
// message, so NaN or empty input cannot reach OGRE (the Display validates first).
// UI thread only.
#include <OgreMaterial.h>
#include <OgreQuaternion.h>
#include <OgreVector3.h>

#include <memory>

#include "damn_rviz/histogram_geometry.h"
#include "damn_rviz/vote_histogram_settings.h"

namespace Ogre {
class ManualObject;
class SceneManager;
class SceneNode;
}  // namespace Ogre

namespace rviz {
class BillboardLine;
class MovableText;
}  // namespace rviz

namespace damn_rviz {

class VoteHistogramVisual {
 public:
  VoteHistogramVisual(Ogre::SceneManager* scene_manager, Ogre::SceneNode* parent_node);
  ~VoteHistogramVisual();
  VoteHistogramVisual(const VoteHistogramVisual&) = delete;
  VoteHistogramVisual& operator=(const VoteHistogramVisual&) = delete;

  // Replaces everything drawn by `scene`.
  void update(const HistogramScene& scene, const VoteHistogramSettings& settings);
  // Pose of the message's frame in the fixed frame.
  void setFramePose(const Ogre::Vector3& position, const Ogre::Quaternion& orientation);
  // Draws nothing until the next update().
  void clear();

  std::size_t barVertexCount() const { return bar_vertices_; }

 private:
  Ogre::SceneManager* scene_manager_;
  Ogre::SceneNode* frame_node_;
  Ogre::SceneNode* label_node_;
  Ogre::ManualObject* fan_;
  Ogre::ManualObject* bars_;
  std::unique_ptr<rviz::BillboardLine> command_;
  rviz::MovableText* label_;
  Ogre::MaterialPtr material_;
  std::size_t bar_vertices_ = 0;
};

}  // namespace damn_rviz
