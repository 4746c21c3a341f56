#pragma once
// The VotesPanel's chart (the paper's Figure 2 layout): one row per behavior (its votes,
// weight and desired command), then the combined votes (c) and the smoothed votes with the
// chosen command (d), against the command axis. Paints only from a VotesChartData that
// passed checkChartData(); no ROS. A coupled (2-D) state is painted as an image of the fused
// grid with the command marked (paintGrid). Paint time is measured for the panel's log.
#include <QWidget>

#include <cstddef>

#include "damn_rviz/votes_chart_data.h"

namespace damn_rviz {

class VotesChart : public QWidget {
  Q_OBJECT
 public:
  explicit VotesChart(QWidget* parent = nullptr);

  // Shows `data` (must pass checkChartData(), else the chart is cleared) with `settings`.
  // Returns false if the data was refused.
  bool setData(const VotesChartData& data, const VotesChartSettings& settings);
  // Nothing to paint: the chart shows `text` (e.g. "waiting for damn/turn/state").
  void clear(const QString& text);
  bool hasData() const { return has_data_; }

  std::size_t paintCount() const { return paints_; }
  double paintMeanMs() const { return paints_ ? paint_sum_ms_ / paints_ : 0.0; }
  double paintMaxMs() const { return paint_max_ms_; }

  // A grid state: where the command's cross-hair was last painted (widget pixels); (-1, -1) if not.
  QPointF commandPixel() const { return command_pixel_; }

  QSize sizeHint() const override { return QSize(400, 320); }
  QSize minimumSizeHint() const override { return QSize(200, 160); }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  // A coupled state: the smoothed grid as an image (turn across, speed up), the command marked.
  void paintGrid(QPainter& p);

  VotesChartData data_;
  VotesChartSettings settings_;
  bool has_data_ = false;
  QString placeholder_;
  QPointF command_pixel_{-1.0, -1.0};
  std::size_t paints_ = 0;
  double paint_sum_ms_ = 0.0, paint_max_ms_ = 0.0;
};

}  // namespace damn_rviz
