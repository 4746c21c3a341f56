#pragma once
// damn_rviz/FieldOfRegard: draws damn_msgs/FieldOfRegardState (damn/field_of_regard/state) in
// its header frame (odom): every pan-tilt option's ground footprint shaded by its vote and the
// chosen one darkest (Rosenblatt and Thorpe, Figure 3). Properties only; geometry in
// field_of_regard_geometry.h, OGRE in field_of_regard_visual.h.
#ifndef Q_MOC_RUN
#include <damn_msgs/FieldOfRegardState.h>
#include <rviz/message_filter_display.h>

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "damn_rviz/field_of_regard_geometry.h"
#endif

namespace rviz {
class BoolProperty;
class ColorProperty;
class EnumProperty;
class FloatProperty;
}  // namespace rviz

namespace damn_rviz {

class FieldOfRegardVisual;

class FieldOfRegardDisplay : public rviz::MessageFilterDisplay<damn_msgs::FieldOfRegardState> {
  Q_OBJECT
 public:
  FieldOfRegardDisplay();
  ~FieldOfRegardDisplay() override;
  void reset() override;
  // Also logs each change of a status's level (headless runs and tests can see it).
  void setStatus(rviz::StatusProperty::Level level, const QString& name, const QString& text) override;

 protected:
  void onInitialize() override;
  void processMessage(const damn_msgs::FieldOfRegardState::ConstPtr& msg) override;

 private Q_SLOTS:
  void updateSettings();

 private:
  void render();

  rviz::EnumProperty* votes_property_;
  rviz::EnumProperty* shading_property_;
  rviz::EnumProperty* palette_property_;
  rviz::FloatProperty* alpha_property_;
  rviz::BoolProperty* show_options_property_;
  rviz::BoolProperty* show_outlines_property_;
  rviz::ColorProperty* chosen_color_property_;
  rviz::FloatProperty* chosen_alpha_property_;
  rviz::FloatProperty* height_property_;

  FieldOfRegardSettings settings_;
  std::unique_ptr<FieldOfRegardVisual> visual_;
  FieldOfRegardScene scene_;
  damn_msgs::FieldOfRegardState::ConstPtr last_;
  std::mutex status_mutex_;  // setStatus may come from the tf filter's thread
  std::map<std::string, int> status_levels_;
};

}  // namespace damn_rviz
