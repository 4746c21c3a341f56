#include "damn_rviz/vote_histogram_display.h"

#include <OgreSceneNode.h>
#include <rviz/display_context.h>
#include <rviz/frame_manager.h>
#include <rviz/properties/bool_property.h>
#include <rviz/properties/color_property.h>
#include <rviz/properties/enum_property.h>
#include <rviz/properties/float_property.h>
#include <rviz/properties/property.h>
#include <rviz/properties/tf_frame_property.h>
#include <pluginlib/class_list_macros.hpp>

#include "damn_rviz/display_frame.h"
#include "damn_rviz/grid_fan_geometry.h"
#include "damn_rviz/vote_histogram_visual.h"

namespace damn_rviz {

namespace {
Color toColor(const QColor& q) {
  return Color{static_cast<float>(q.redF()), static_cast<float>(q.greenF()), static_cast<float>(q.blueF()), 1.f};
}
const char* levelName(int level) {
  switch (level) {
    case rviz::StatusProperty::Ok: return "Ok";
    case rviz::StatusProperty::Warn: return "Warn";
    case rviz::StatusProperty::Error: return "Error";
    default: return "?";
  }
}
}  // namespace

VoteHistogramDisplay::VoteHistogramDisplay() : default_frame_("base_link") {
  frame_property_ =
      new rviz::TfFrameProperty("Frame", "base_link",
                                "Frame of messages whose header.frame_id is empty (the arbiter leaves it empty: "
                                "votes are in the vehicle frame).",
                                this, nullptr, false, SLOT(updateFrame()));
  layout_property_ = new rviz::EnumProperty(
      "Layout", "Auto",
      "Arcs: each option is a circular arc of that curvature (turn). Axis: options along a "
      "straight lateral axis (speed or any other space). Auto: arcs for space 'turn', else axis.",
      this, SLOT(updateSettings()));
  layout_property_->addOption("Auto", static_cast<int>(Layout::kAuto));
  layout_property_->addOption("Arcs", static_cast<int>(Layout::kArcs));
  layout_property_->addOption("Axis", static_cast<int>(Layout::kAxis));
  arc_length_property_ = new rviz::FloatProperty("Arc Length", 4.0,
                                                 "m, length of each candidate arc; the first "
                                                 "ring of bars stands at its end.",
                                                 this, SLOT(updateSettings()));
  arc_length_property_->setMin(0.1);
  axis_distance_property_ = new rviz::FloatProperty("Axis Distance", 2.0,
                                                    "m ahead of the frame origin of the "
                                                    "first ring of bars (axis layout).",
                                                    this, SLOT(updateSettings()));
  axis_distance_property_->setMin(0.0);
  axis_width_property_ = new rviz::FloatProperty("Axis Width", 4.0,
                                                 "m from the first option (right) to the last "
                                                 "option (left) (axis layout).",
                                                 this, SLOT(updateSettings()));
  axis_width_property_->setMin(0.1);
  height_scale_property_ = new rviz::FloatProperty("Height Scale", 1.0,
                                                   "m of bar height per unit vote (votes are "
                                                   "in [-1, 1]; negative votes point down).",
                                                   this, SLOT(updateSettings()));
  height_scale_property_->setMin(0.001);
  bar_width_property_ = new rviz::FloatProperty("Bar Width", 0.8, "Bar width as a fraction of the option spacing.",
                                                this, SLOT(updateSettings()));
  bar_width_property_->setMin(0.05);
  bar_width_property_->setMax(1.0);
  ring_spacing_property_ = new rviz::FloatProperty("Ring Spacing", 0.6,
                                                   "m between successive rows of bars "
                                                   "(behaviors, combined, smoothed).",
                                                   this, SLOT(updateSettings()));
  ring_spacing_property_->setMin(0.0);
  alpha_property_ =
      new rviz::FloatProperty("Alpha", 1.0, "Opacity of the fan and the bars.", this, SLOT(updateSettings()));
  alpha_property_->setMin(0.0);
  alpha_property_->setMax(1.0);

  show_fan_property_ = new rviz::BoolProperty("Show Fan", true,
                                              "Draw each candidate coloured by its smoothed "
                                              "vote (vetoed options black).",
                                              this, SLOT(updateSettings()));
  palette_property_ = new rviz::EnumProperty("Palette", "Red-Green", "Vote colours of the fan, -1 .. +1.",
                                             show_fan_property_, SLOT(updateSettings()), this);
  palette_property_->addOption("Red-Green", static_cast<int>(Palette::kRedGreen));
  palette_property_->addOption("Grayscale", static_cast<int>(Palette::kGrayscale));
  palette_property_->addOption("Jet", static_cast<int>(Palette::kJet));

  show_combined_property_ = new rviz::BoolProperty("Show Combined", true,
                                                   "Bars of the normalized weighted sum "
                                                   "(paper Figure 2 c).",
                                                   this, SLOT(updateSettings()));
  combined_color_property_ = new rviz::ColorProperty("Color", QColor(255, 170, 0), "Colour of the combined bars.",
                                                     show_combined_property_, SLOT(updateSettings()), this);
  show_smoothed_property_ = new rviz::BoolProperty("Show Smoothed", true,
                                                   "Bars of the smoothed votes the peak is "
                                                   "taken from (paper Figure 2 d).",
                                                   this, SLOT(updateSettings()));
  smoothed_color_property_ = new rviz::ColorProperty("Color", QColor(0, 170, 255), "Colour of the smoothed bars.",
                                                     show_smoothed_property_, SLOT(updateSettings()), this);

  behaviors_property_ = new rviz::Property("Behaviors", QVariant(),
                                           "One entry per behavior seen: show its bars "
                                           "(paper Figure 2 a, b). Inactive behaviors are drawn faded.",
                                           this);
  bar_mode_property_ = new rviz::EnumProperty("Bar Mode", "Side by side",
                                              "Side by side: one row per behavior. "
                                              "Stacked: one row, each option's bars stacked (weight-scaled, they add "
                                              "up to the combined vote).",
                                              this, SLOT(updateSettings()));
  bar_mode_property_->addOption("Side by side", static_cast<int>(BarMode::kSideBySide));
  bar_mode_property_->addOption("Stacked", static_cast<int>(BarMode::kStacked));
  scaling_property_ = new rviz::EnumProperty("Behavior Votes", "Weight-scaled",
                                             "Weight-scaled: w * v / (sum of the "
                                             "active weights), the behavior's share of the combined vote. Raw: v.",
                                             this, SLOT(updateSettings()));
  scaling_property_->addOption("Weight-scaled", 1);
  scaling_property_->addOption("Raw", 0);

  show_command_property_ = new rviz::BoolProperty("Show Command", true, "Highlight the chosen command's candidate.",
                                                  this, SLOT(updateSettings()));
  command_color_property_ = new rviz::ColorProperty("Color", QColor(255, 255, 255),
                                                    "Colour of the command and its "
                                                    "label.",
                                                    show_command_property_, SLOT(updateSettings()), this);
  command_width_property_ = new rviz::FloatProperty("Width", 0.05, "m, width of the command line.",
                                                    show_command_property_, SLOT(updateSettings()), this);
  command_width_property_->setMin(0.001);
  show_text_property_ = new rviz::BoolProperty("Show Label", true,
                                               "Label with the command value and the best "
                                               "option before interpolation (or why there is no valid command).",
                                               this, SLOT(updateSettings()));
  text_size_property_ = new rviz::FloatProperty("Size", 0.25, "m, character height of the label.", show_text_property_,
                                                SLOT(updateSettings()), this);
  text_size_property_->setMin(0.01);
}

VoteHistogramDisplay::~VoteHistogramDisplay() { raw_sub_.shutdown(); }

void VoteHistogramDisplay::onInitialize() {
  MFDClass::onInitialize();
  frame_property_->setFrameManager(context_->getFrameManager());
  {
    std::lock_guard<std::mutex> lock(frame_mutex_);
    fixed_frame_copy_ = fixed_frame_.toStdString();
  }
  visual_ = std::make_unique<VoteHistogramVisual>(context_->getSceneManager(), scene_node_);
  updateFrame();
  updateSettings();
  ROS_INFO_NAMED("damn_rviz", "VoteHistogram '%s': initialized", qPrintable(getName()));
}

void VoteHistogramDisplay::load(const rviz::Config& config) {
  MFDClass::load(config);
  rviz::Config behaviors = config.mapGetChild("Behaviors");
  for (rviz::Config::MapIterator it = behaviors.mapIterator(); it.isValid(); it.advance()) {
    bool shown = true;
    if (behaviors.mapGetBool(it.currentKey(), &shown)) loaded_behaviors_[it.currentKey().toStdString()] = shown;
  }
  for (const auto& kv : loaded_behaviors_) addBehaviorProperty(kv.first);
}

void VoteHistogramDisplay::reset() {
  MFDClass::reset();
  if (visual_) visual_->clear();
  last_.reset();
}

void VoteHistogramDisplay::setStatus(rviz::StatusProperty::Level level, const QString& name, const QString& text) {
  MFDClass::setStatus(level, name, text);
  bool changed = false;
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    auto it = status_levels_.find(name.toStdString());
    changed = it == status_levels_.end() || it->second != level;
    status_levels_[name.toStdString()] = level;
  }
  if (changed)
    ROS_INFO_NAMED("damn_rviz", "VoteHistogram '%s' status %s %s: %s", qPrintable(getName()), qPrintable(name),
                   levelName(level), qPrintable(text));
}

void VoteHistogramDisplay::subscribe() {
  if (!isEnabled()) return;
  const std::string topic = topic_property_->getTopicStd();
  if (topic.empty()) {
    setStatus(rviz::StatusProperty::Error, "Topic", "no topic set");
    return;
  }
  try {
    ros::TransportHints hints =
        unreliable_property_->getBool() ? ros::TransportHints().unreliable() : ros::TransportHints().reliable();
    raw_sub_ = update_nh_.subscribe<damn_msgs::ArbiterState>(
        topic, static_cast<uint32_t>(queue_size_property_->getInt()), &VoteHistogramDisplay::onRawMessage, this, hints);
    setStatus(rviz::StatusProperty::Ok, "Topic", "OK");
  } catch (const ros::Exception& e) {
    setStatus(rviz::StatusProperty::Error, "Topic", QString("Error subscribing: ") + e.what());
  }
}

void VoteHistogramDisplay::unsubscribe() {
  raw_sub_.shutdown();
  MFDClass::unsubscribe();
}

void VoteHistogramDisplay::onRawMessage(const damn_msgs::ArbiterState::ConstPtr& msg) {
  damn_msgs::ArbiterState::ConstPtr m = msg;
  bool in_fixed_frame = false;
  {
    std::lock_guard<std::mutex> lock(frame_mutex_);
    if (msg->header.frame_id.empty()) {
      auto copy = boost::make_shared<damn_msgs::ArbiterState>(*msg);
      copy->header.frame_id = default_frame_;
      m = copy;
    }
    in_fixed_frame = m->header.frame_id == fixed_frame_copy_;
  }
  // Already in the fixed frame: no transform needed (works without any tf, e.g. the demo).
  if (in_fixed_frame)
    incomingMessage(m);
  else
    tf_filter_->add(m);
}

void VoteHistogramDisplay::fixedFrameChanged() {
  MFDClass::fixedFrameChanged();
  std::lock_guard<std::mutex> lock(frame_mutex_);
  fixed_frame_copy_ = fixed_frame_.toStdString();
}

void VoteHistogramDisplay::updateFrame() {
  {
    std::lock_guard<std::mutex> lock(frame_mutex_);
    default_frame_ = frame_property_->getFrameStd();
  }
  if (visual_) reset();
}

void VoteHistogramDisplay::addBehaviorProperty(const std::string& name) {
  if (behavior_properties_.count(name)) return;
  auto it = loaded_behaviors_.find(name);
  const bool shown = it == loaded_behaviors_.end() ? true : it->second;
  behavior_properties_[name] = new rviz::BoolProperty(QString::fromStdString(name), shown, "Show this behavior's bars.",
                                                      behaviors_property_, SLOT(updateSettings()), this);
}

void VoteHistogramDisplay::updateSettings() {
  VoteHistogramSettings& s = settings_;
  s.layout = static_cast<Layout>(layout_property_->getOptionInt());
  s.arc_length = arc_length_property_->getFloat();
  s.axis_width = axis_width_property_->getFloat();
  s.axis_distance = axis_distance_property_->getFloat();
  s.height_scale = height_scale_property_->getFloat();
  s.bar_width = bar_width_property_->getFloat();
  s.ring_spacing = ring_spacing_property_->getFloat();
  s.alpha = alpha_property_->getFloat();
  s.show_fan = show_fan_property_->getBool();
  s.palette = static_cast<Palette>(palette_property_->getOptionInt());
  s.show_combined = show_combined_property_->getBool();
  s.combined_color = toColor(combined_color_property_->getColor());
  s.show_smoothed = show_smoothed_property_->getBool();
  s.smoothed_color = toColor(smoothed_color_property_->getColor());
  s.behaviors.clear();
  for (const auto& kv : behavior_properties_) s.behaviors[kv.first] = kv.second->getBool();
  s.bar_mode = static_cast<BarMode>(bar_mode_property_->getOptionInt());
  s.weight_scaled = scaling_property_->getOptionInt() == 1;
  s.show_command = show_command_property_->getBool();
  s.command_color = toColor(command_color_property_->getColor());
  s.command_width = command_width_property_->getFloat();
  s.show_text = show_text_property_->getBool();
  s.text_size = text_size_property_->getFloat();
  updateVisibility();
  render();
}

void VoteHistogramDisplay::updateVisibility() {
  const bool grid = last_ && isGridState(*last_);  // drawn as arcs: the Arcs properties apply
  const Layout layout = grid && settings_.layout == Layout::kAuto
                            ? Layout::kArcs
                            : effectiveLayout(settings_.layout, last_space_.empty() ? "turn" : last_space_);
  arc_length_property_->setHidden(layout != Layout::kArcs);
  axis_width_property_->setHidden(layout != Layout::kAxis);
  axis_distance_property_->setHidden(layout != Layout::kAxis);
  palette_property_->setHidden(!settings_.show_fan);
  combined_color_property_->setHidden(!settings_.show_combined);
  smoothed_color_property_->setHidden(!settings_.show_smoothed);
  bool any_behavior = false;
  for (const auto& kv : settings_.behaviors) any_behavior |= kv.second;
  if (behavior_properties_.empty()) any_behavior = true;  // not known yet: all will be shown
  bar_mode_property_->setHidden(!any_behavior);
  scaling_property_->setHidden(!any_behavior);
  int rows = (settings_.show_combined ? 1 : 0) + (settings_.show_smoothed ? 1 : 0);
  if (any_behavior)
    rows += settings_.bar_mode == BarMode::kStacked ? 1 : std::max<std::size_t>(1, behavior_properties_.size());
  ring_spacing_property_->setHidden(rows < 2 && !settings_.show_command);
  command_color_property_->setHidden(!settings_.show_command && !settings_.show_text);
  command_width_property_->setHidden(!settings_.show_command);
  text_size_property_->setHidden(!settings_.show_text);
  // A coupled state has no bars (4941 options): their properties do not apply.
  for (rviz::Property* bars :
       std::initializer_list<rviz::Property*>{show_combined_property_, show_smoothed_property_, behaviors_property_,
                                              height_scale_property_, bar_width_property_})
    bars->setHidden(grid);
  if (grid) {
    bar_mode_property_->setHidden(true);
    scaling_property_->setHidden(true);
  }
}

void VoteHistogramDisplay::processMessage(const damn_msgs::ArbiterState::ConstPtr& msg) {
  const auto t0 = std::chrono::steady_clock::now();
  Ogre::Vector3 position;
  Ogre::Quaternion orientation;
  std::string error = validateState(*msg);
  if (error.empty() && isGridState(*msg)) error = gridLayoutError(*msg, settings_.layout);
  const Accept accept = acceptMessage(this, context_, msg->header, error, &position, &orientation);
  if (accept == Accept::kInvalid) {  // never hand OGRE a bad message: show nothing
    visual_->clear();
    last_.reset();
  }
  if (accept != Accept::kOk) return;
  if (isGridState(*msg)) {
    const damn_msgs::VoteAxis &a0 = msg->axes[0], &a1 = msg->axes[1];
    setStatus(rviz::StatusProperty::Ok, "Message",
              QString("space '%1', %2 x %3 options (%4 x %5), %6 behaviors")
                  .arg(msg->space.c_str())
                  .arg(a0.count)
                  .arg(a1.count)
                  .arg(a0.name.c_str(), a1.name.c_str())
                  .arg(msg->behaviors.size()));
  } else {
    setStatus(rviz::StatusProperty::Ok, "Message",
              QString("space '%1', %2 options, %3 behaviors")
                  .arg(msg->space.c_str())
                  .arg(msg->combined.size())
                  .arg(msg->behaviors.size()));
  }
  if (msg->valid && isGridState(*msg))
    setStatus(rviz::StatusProperty::Ok, "Command",
              QString("k=%1 %2, v=%3 %4")
                  .arg(msg->commands[0], 0, 'f', 4)
                  .arg(unitOf(msg->axes[0].name).c_str())
                  .arg(msg->commands[1], 0, 'f', 2)
                  .arg(unitOf(msg->axes[1].name).c_str()));
  else if (msg->valid)
    setStatus(rviz::StatusProperty::Ok, "Command", QString("%1 %2").arg(msg->command).arg(unitOf(msg->space).c_str()));
  else
    setStatus(rviz::StatusProperty::Warn, "Command", QString("no valid command: ") + msg->reason.c_str());

  bool new_behaviors = false;
  for (const damn_msgs::BehaviorState& b : msg->behaviors) {
    if (!behavior_properties_.count(b.name)) {
      addBehaviorProperty(b.name);
      new_behaviors = true;
    }
  }
  const bool new_space = msg->space != last_space_;
  last_space_ = msg->space;
  last_ = msg;
  visual_->setFramePose(position, orientation);
  if (new_behaviors || new_space)
    updateSettings();  // renders
  else
    render();

  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ++timed_;
  time_sum_ms_ += ms;
  time_max_ms_ = std::max(time_max_ms_, ms);
  if (timed_ == 100 || timed_ % 1000 == 0) {
    ROS_INFO_NAMED("damn_rviz",
                   "VoteHistogram '%s': update time %.3f ms mean, %.3f ms max over %zu messages "
                   "(%zu bar vertices)",
                   qPrintable(getName()), time_sum_ms_ / timed_, time_max_ms_, timed_, visual_->barVertexCount());
  }
}

void VoteHistogramDisplay::render() {
  if (!visual_ || !last_) return;
  // The Layout property may have changed since the grid state was accepted.
  const std::string error = isGridState(*last_) ? gridLayoutError(*last_, settings_.layout) : "";
  if (!error.empty()) {
    visual_->clear();
    setStatus(rviz::StatusProperty::Error, "Message", QString::fromStdString(error));
    context_->queueRender();
    return;
  }
  buildScene(*last_, settings_, &scene_);
  visual_->update(scene_, settings_);
  context_->queueRender();
}

}  // namespace damn_rviz

PLUGINLIB_EXPORT_CLASS(damn_rviz::VoteHistogramDisplay, rviz::Display)
