#pragma once
// The OGRE objects of one FieldOfRegard display: the footprints' fill (triangle list), their
// outlines (line list) and the chosen footprint's outline (line strip). It uploads a
// FieldOfRegardScene and never sees a message, so NaN cannot reach OGRE. UI thread only.
#include <OgreMaterial.h>
#include <OgreQuaternion.h>
#include <OgreVector3.h>

#include "damn_rviz/field_of_regard_geometry.h"

namespace Ogre {
class ManualObject;
class SceneManager;
class SceneNode;
}  // namespace Ogre

namespace damn_rviz {

class FieldOfRegardVisual {
 public:
  FieldOfRegardVisual(Ogre::SceneManager* scene_manager, Ogre::SceneNode* parent_node);
  ~FieldOfRegardVisual();
  FieldOfRegardVisual(const FieldOfRegardVisual&) = delete;
  FieldOfRegardVisual& operator=(const FieldOfRegardVisual&) = delete;

  void update(const FieldOfRegardScene& scene);
  void setFramePose(const Ogre::Vector3& position, const Ogre::Quaternion& orientation);
  void clear();
  std::size_t fillVertexCount() const { return fill_vertices_; }

 private:
  Ogre::SceneManager* scene_manager_;
  Ogre::SceneNode* frame_node_;
  Ogre::ManualObject* fill_;
  Ogre::ManualObject* outline_;
  Ogre::ManualObject* chosen_;
  Ogre::MaterialPtr material_;
  std::size_t fill_vertices_ = 0;
};

}  // namespace damn_rviz
