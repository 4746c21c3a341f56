#include "damn_rviz/votes_panel.h"

#include <damn_msgs/SetWeights.h>
#include <rviz/config.h>
#include <pluginlib/class_list_macros.hpp>

#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>

#include "damn_rviz/votes_chart.h"
#include "damn_rviz/votes_panel_ros.h"

namespace damn_rviz {

namespace {
constexpr double kHoldSeconds = 1.0;  // after a call, the slider keeps the user's value this long
bool validSpace(const QString& s) {
  static const QRegularExpression re("^[A-Za-z][A-Za-z0-9_]*$");
  return re.match(s).hasMatch();
}
}  // namespace

VotesPanel::VotesPanel(QWidget* parent) : rviz::Panel(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout();
  top->addWidget(new QLabel("Space:"));
  space_edit_ = new QLineEdit(space_);
  space_edit_->setObjectName("space_edit");
  space_edit_->setToolTip("Command space of the arbiter: shows damn/<space>/state, tunes damn/<space>/set_weights");
  top->addWidget(space_edit_);
  topic_label_ = new QLabel();
  topic_label_->setObjectName("topic_label");
  top->addWidget(topic_label_, 1);
  layout->addLayout(top);

  info_label_ = new QLabel("waiting for a state");
  info_label_->setObjectName("info_label");
  layout->addWidget(info_label_);
  error_label_ = new QLabel();
  error_label_->setObjectName("error_label");
  error_label_->setStyleSheet("QLabel { color: white; background-color: #b00020; padding: 2px; }");
  error_label_->setWordWrap(true);
  error_label_->hide();
  layout->addWidget(error_label_);

  chart_ = new VotesChart();
  chart_->setObjectName("chart");
  layout->addWidget(chart_, 1);

  auto* box = new QGroupBox("Weights (set_weights)");
  weights_layout_ = new QGridLayout(box);
  weights_layout_->setColumnStretch(1, 1);
  layout->addWidget(box);
  call_label_ = new QLabel();
  call_label_->setObjectName("call_label");
  call_label_->setWordWrap(true);
  layout->addWidget(call_label_);

  connect(space_edit_, SIGNAL(editingFinished()), this, SLOT(onSpaceEdited()));
  nh_ = std::make_unique<ros::NodeHandle>();
  nh_->setCallbackQueue(&queue_);
  spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
  spinner_->start();
  worker_ = std::thread(&VotesPanel::workerLoop, this);
  chart_->clear("waiting for a state");
}

VotesPanel::~VotesPanel() {
  {
    std::lock_guard<std::mutex> lock(call_mutex_);
    stop_ = true;
  }
  call_cv_.notify_all();
  sub_.shutdown();
  spinner_->stop();
  if (worker_.joinable()) worker_.join();
}

void VotesPanel::onInitialize() {
  setSpace(space_);
  ROS_INFO_NAMED("damn_rviz", "VotesPanel '%s': initialized (space %s)", qPrintable(getName()), qPrintable(space_));
}

void VotesPanel::load(const rviz::Config& config) {
  rviz::Panel::load(config);
  float max_weight = 1.0f;
  if (config.mapGetFloat("Max Weight", &max_weight)) setMaxWeight(max_weight);
  QString space;
  if (config.mapGetString("Space", &space) && validSpace(space)) setSpace(space);
  ROS_INFO_NAMED("damn_rviz", "VotesPanel '%s': loaded (space %s, max weight %g)", qPrintable(getName()),
                 qPrintable(space_), max_weight_);
}

void VotesPanel::save(rviz::Config config) const {
  rviz::Panel::save(config);
  config.mapSetValue("Space", space_);
  config.mapSetValue("Max Weight", max_weight_);
}

void VotesPanel::setMaxWeight(double max_weight) {
  if (!(max_weight > 0.0) || !std::isfinite(max_weight)) return;
  if (max_weight != max_weight_) Q_EMIT configChanged();
  max_weight_ = max_weight;
}

void VotesPanel::onSpaceEdited() {
  const QString s = space_edit_->text().trimmed();
  if (s == space_) return;
  if (!validSpace(s)) {
    space_edit_->setText(space_);
    showError("not a space name: '" + s.toStdString() + "'");
    return;
  }
  setSpace(s);
  Q_EMIT configChanged();
}

void VotesPanel::setSpace(const QString& space) {
  space_ = space;
  {
    QSignalBlocker block(space_edit_);
    space_edit_->setText(space);
  }
  const std::string topic = "damn/" + space.toStdString() + "/state";
  service_ = "damn/" + space.toStdString() + "/set_weights";
  sub_.shutdown();
  {
    std::lock_guard<std::mutex> lock(data_mutex_);
    latest_ok_ = false;
    latest_error_.clear();
  }
  sub_ = nh_->subscribe<damn_msgs::ArbiterState>(topic, 2, &VotesPanel::onState, this);
  topic_label_->setText(QString::fromStdString(nh_->resolveName(topic)));
  clearRows();
  error_label_->hide();
  call_label_->clear();
  info_label_->setText("waiting for " + topic_label_->text());
  chart_->clear("waiting for " + topic_label_->text());
}

void VotesPanel::onState(const damn_msgs::ArbiterState::ConstPtr& msg) {
  // ROS thread: convert and validate here, hand plain data to the UI thread.
  VotesChartData data;
  const std::string error = chartDataFromState(*msg, &data);
  bool post = false;
  {
    std::lock_guard<std::mutex> lock(data_mutex_);
    latest_ok_ = error.empty();
    latest_error_ = error;
    if (latest_ok_) latest_ = std::move(data);
    post = !data_pending_;
    data_pending_ = true;
  }
  if (post) QMetaObject::invokeMethod(this, "applyLatest", Qt::QueuedConnection);
}

void VotesPanel::applyLatest() {
  VotesChartData data;
  std::string error;
  bool ok = false;
  {
    std::lock_guard<std::mutex> lock(data_mutex_);
    data_pending_ = false;
    ok = latest_ok_;
    error = latest_error_;
    if (ok) data = latest_;
  }
  if (!ok) {
    if (!error.empty()) showError(error);
    return;
  }
  showData(data);
}

void VotesPanel::showError(const std::string& error) {
  chart_->clear("no chart: invalid state");
  error_label_->setText(QString::fromStdString("Error: " + error));
  error_label_->show();
  logStatus("error: " + error);
}

void VotesPanel::showData(const VotesChartData& data) {
  // Hard left on the left, as in the paper (a grid: its turn axis).
  chart_settings_.reverse_axis = isGrid(data) ? data.axes[0].name == "turn" : data.space == "turn";
  if (!chart_->setData(data, chart_settings_)) {  // cannot happen: checked by chartDataFromState
    showError(checkChartData(data));
    return;
  }
  error_label_->hide();
  QString info = QString("mode %1 · weight set %2 · ")
                     .arg(QString::fromStdString(data.mode),
                          data.weight_set.empty() ? QString("(none)")
                                                  : QString("'%1'").arg(QString::fromStdString(data.weight_set)));
  if (data.valid && isGrid(data))
    info += QString("command k=%1 %2, v=%3 %4")
                .arg(data.commands[0], 0, 'g', 4)
                .arg(QString::fromStdString(data.axes[0].unit))
                .arg(data.commands[1], 0, 'g', 4)
                .arg(QString::fromStdString(data.axes[1].unit));
  else
    info += data.valid ? QString("command %1 %2").arg(data.command, 0, 'g', 4).arg(QString::fromStdString(data.unit))
                       : QString("no valid command: %1").arg(QString::fromStdString(data.reason));
  info_label_->setText(info);
  bool same = data.behaviors.size() == row_order_.size();
  for (std::size_t i = 0; same && i < data.behaviors.size(); ++i) same = data.behaviors[i].name == row_order_[i];
  if (!same) rebuildRows(data);
  updateRows(data);
  const std::string options = isGrid(data)
                                  ? std::to_string(data.axes[0].count) + " x " + std::to_string(data.axes[1].count) +
                                        " options (" + data.axes[0].name + " x " + data.axes[1].name + ")"
                                  : std::to_string(data.combined.size()) + " options";
  logStatus("ok: space " + data.space + ", " + options + ", " + std::to_string(data.behaviors.size()) + " behaviors");
  ++states_;
  if (states_ == 50 || states_ % 1000 == 0)
    ROS_INFO_NAMED("damn_rviz", "VotesPanel '%s': paint time %.3f ms mean, %.3f ms max over %zu paints (%zu states)",
                   qPrintable(getName()), chart_->paintMeanMs(), chart_->paintMaxMs(), chart_->paintCount(), states_);
  // A grid: where the command is marked on the screen, so a screenshot test can look there.
  if (isGrid(data) && states_ == 50 && chart_->commandPixel().x() >= 0) {
    const QPoint g = chart_->mapToGlobal(chart_->commandPixel().toPoint());
    ROS_INFO_NAMED("damn_rviz", "VotesPanel '%s': command marked at screen (%d, %d)", qPrintable(getName()), g.x(),
                   g.y());
  }
}

void VotesPanel::clearRows() {
  for (auto& kv : rows_) {
    delete kv.second.name;
    delete kv.second.slider;
    delete kv.second.value;
    delete kv.second.state;
  }
  rows_.clear();
  row_order_.clear();
}

void VotesPanel::rebuildRows(const VotesChartData& data) {
  clearRows();
  int r = 0;
  for (const ChartBehavior& b : data.behaviors) {
    BehaviorRow row;
    const QString name = QString::fromStdString(b.name);
    row.name = new QLabel(name);
    row.slider = new QSlider(Qt::Horizontal);
    row.slider->setObjectName("weight_" + name);
    row.slider->setToolTip("Weight of " + name + ": calls " + QString::fromStdString(service_));
    row.slider->setProperty("behavior", name);
    row.value = new QLabel();
    row.value->setObjectName("weight_value_" + name);
    row.value->setMinimumWidth(row.value->fontMetrics().horizontalAdvance("w 0.000"));
    row.state = new QLabel();
    row.state->setObjectName("state_" + name);
    row.state->setMinimumWidth(row.state->fontMetrics().horizontalAdvance("never received"));
    weights_layout_->addWidget(row.name, r, 0);
    weights_layout_->addWidget(row.slider, r, 1);
    weights_layout_->addWidget(row.value, r, 2);
    weights_layout_->addWidget(row.state, r, 3);
    connect(row.slider, SIGNAL(valueChanged(int)), this, SLOT(onSliderValue(int)));
    rows_[b.name] = row;
    row_order_.push_back(b.name);
    ++r;
  }
}

void VotesPanel::updateRows(const VotesChartData& data) {
  std::vector<double> weights;
  for (const ChartBehavior& b : data.behaviors) weights.push_back(b.weight);
  const WeightSliderScale scale = scaleFor(max_weight_, weights);
  const auto now = std::chrono::steady_clock::now();
  bool dragging = false;
  for (auto& kv : rows_) dragging |= kv.second.slider->isSliderDown();
  if (!dragging) scale_ = scale;  // never rescale under the user's hand
  for (const ChartBehavior& b : data.behaviors) {
    BehaviorRow& row = rows_[b.name];
    row.weight = b.weight;
    row.state->setText(QString::fromStdString(behaviorStateText(b)));
    row.name->setEnabled(b.active);
    if (row.slider->isSliderDown() || now < row.hold_until) continue;
    QSignalBlocker block(row.slider);  // programmatic: no set_weights
    row.slider->setRange(0, scale_.steps);
    row.slider->setValue(sliderFromWeight(scale_, b.weight));
    row.value->setText(QString("w %1").arg(b.weight, 0, 'f', 3));
  }
}

void VotesPanel::onSliderValue(int position) {
  auto* slider = qobject_cast<QSlider*>(sender());
  if (!slider) return;
  const std::string behavior = slider->property("behavior").toString().toStdString();
  auto it = rows_.find(behavior);
  if (it == rows_.end()) return;
  const WeightsRequest req = makeWeightsRequest(behavior, scale_, position, kWeightSetName);
  it->second.hold_until =
      std::chrono::steady_clock::now() +
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(kHoldSeconds));
  it->second.value->setText(QString("w %1").arg(req.weights[0], 0, 'f', 3));
  submit(req);
}

void VotesPanel::submit(const WeightsRequest& request) {
  {
    std::lock_guard<std::mutex> lock(call_mutex_);
    request_ = request;  // a newer value replaces one not sent yet (dragging)
    request_service_ = service_;
    have_request_ = true;
  }
  call_cv_.notify_one();
}

void VotesPanel::workerLoop() {
  for (;;) {
    WeightsRequest req;
    std::string service;
    {
      std::unique_lock<std::mutex> lock(call_mutex_);
      call_cv_.wait(lock, [this] { return stop_ || have_request_; });
      if (stop_) return;
      req = request_;
      service = request_service_;
      have_request_ = false;
    }
    damn_msgs::SetWeights srv;
    srv.request = toServiceRequest(req);
    CallResult result;
    result.behavior = req.behaviors.empty() ? "" : req.behaviors[0];
    result.weight = req.weights.empty() ? 0.f : req.weights[0];
    ros::ServiceClient client = nh_->serviceClient<damn_msgs::SetWeights>(service);
    result.called = client.call(srv);
    result.success = result.called && srv.response.success;
    result.message = result.called ? srv.response.message : "service " + nh_->resolveName(service) + " did not answer";
    QMetaObject::invokeMethod(
        this, [this, result] { onCallResult(result); }, Qt::QueuedConnection);
  }
}

void VotesPanel::onCallResult(const CallResult& r) {
  QString text = QString("set_weights %1 = %2: ").arg(QString::fromStdString(r.behavior)).arg(r.weight, 0, 'f', 3);
  auto it = rows_.find(r.behavior);
  if (r.success) {
    call_label_->setStyleSheet("");
    call_label_->setText(text + QString::fromStdString(r.message));
    if (it != rows_.end())  // keep the user's value until the arbiter's next states show it
      it->second.hold_until =
          std::chrono::steady_clock::now() +
          std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(kHoldSeconds));
    ROS_INFO_NAMED("damn_rviz", "VotesPanel '%s': set_weights %s = %.3f: %s", qPrintable(getName()), r.behavior.c_str(),
                   r.weight, r.message.c_str());
  } else {
    call_label_->setStyleSheet("QLabel { color: #b00020; }");
    call_label_->setText(text + "failed: " + QString::fromStdString(r.message));
    if (it != rows_.end()) {  // nothing changed: back to the arbiter's weight
      it->second.hold_until = std::chrono::steady_clock::time_point();
      QSignalBlocker block(it->second.slider);
      it->second.slider->setValue(sliderFromWeight(scale_, it->second.weight));
      it->second.value->setText(QString("w %1").arg(it->second.weight, 0, 'f', 3));
    }
    ROS_WARN_NAMED("damn_rviz", "VotesPanel '%s': set_weights %s = %.3f failed: %s", qPrintable(getName()),
                   r.behavior.c_str(), r.weight, r.message.c_str());
  }
}

void VotesPanel::logStatus(const std::string& text) {
  // Log changes only ("ok: ..." once, each new error once), so headless runs and tests can see them.
  if (text == last_status_) return;
  last_status_ = text;
  ROS_INFO_NAMED("damn_rviz", "VotesPanel '%s' %s", qPrintable(getName()), text.c_str());
}

}  // namespace damn_rviz

PLUGINLIB_EXPORT_CLASS(damn_rviz::VotesPanel, rviz::Panel)
