#include "damn_rviz/votes_chart.h"

#include <QImage>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace damn_rviz {

namespace {

QColor toQColor(const Color& c, double alpha = 1.0) {
  return QColor::fromRgbF(c.r, c.g, c.b, std::max(0.0, std::min(1.0, c.a * alpha)));
}

QString number(double v) { return QString::number(v, 'g', 3); }

struct Row {
  QString title;
  const std::vector<double>* values;
  QColor color;
  bool faded;
  int marker;    // option to mark with a triangle (desired / best), -1 = none
  bool command;  // draw the chosen command
  bool vetoes;   // shade vetoed options
};

}  // namespace

VotesChart::VotesChart(QWidget* parent) : QWidget(parent), placeholder_("no data") {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

bool VotesChart::setData(const VotesChartData& data, const VotesChartSettings& settings) {
  if (!checkChartData(data).empty()) {
    clear("invalid data");
    return false;
  }
  data_ = data;
  settings_ = settings;
  has_data_ = true;
  update();
  return true;
}

void VotesChart::clear(const QString& text) {
  has_data_ = false;
  data_ = VotesChartData();
  command_pixel_ = QPointF(-1.0, -1.0);
  placeholder_ = text;
  update();
}

void VotesChart::paintEvent(QPaintEvent*) {
  const auto t0 = std::chrono::steady_clock::now();
  QPainter p(this);
  p.fillRect(rect(), QColor(252, 252, 252));
  const QFontMetrics fm = p.fontMetrics();
  if (!has_data_) {
    p.setPen(QColor(120, 120, 120));
    p.drawText(rect(), Qt::AlignCenter, placeholder_);
    return;
  }
  p.setRenderHint(QPainter::Antialiasing, true);
  const VotesChartData& d = data_;
  const std::size_t n = d.combined.size();
  if (isGrid(d)) {
    paintGrid(p);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ++paints_;
    paint_sum_ms_ += ms;
    paint_max_ms_ = std::max(paint_max_ms_, ms);
    return;
  }

  std::vector<Row> rows;
  for (std::size_t i = 0; i < d.behaviors.size(); ++i) {
    const ChartBehavior& b = d.behaviors[i];
    // The behavior's desired command: its best option, if it has a preference at all.
    const auto mm = std::minmax_element(b.votes.begin(), b.votes.end());
    const int desired = *mm.second > *mm.first ? argMax(b.votes) : -1;
    QString t = QString("%1  w %2").arg(QString::fromStdString(b.name)).arg(b.weight, 0, 'f', 2);
    if (desired >= 0) t += QString("  wants %1").arg(number(optionValue(d, desired)));
    t += QString("  (%1)").arg(QString::fromStdString(behaviorStateText(b)));
    rows.push_back(Row{t, &b.votes, toQColor(seriesColor(i)), !b.active, desired, false, false});
  }
  const int best = argMax(d.combined);
  rows.push_back(Row{QString("combined (%1)").arg(QString::fromStdString(d.mode)), &d.combined,
                     toQColor(settings_.combined_color), false, best, false, true});
  QString st = "smoothed";
  if (d.valid)
    st += QString("  command %1 %2 (peak option %3)")
              .arg(number(d.command), QString::fromStdString(d.unit), number(optionValue(d, d.peak_index)));
  else
    st += QString("  no valid command: %1").arg(QString::fromStdString(d.reason));
  rows.push_back(Row{st, &d.smoothed, toQColor(settings_.smoothed_color), false, -1, true, true});

  const int margin = 6;
  const int axis_h = fm.height() + 8;
  const double left = margin + fm.horizontalAdvance("-1") + 4;
  const double width = std::max(10.0, this->width() - left - margin);
  const double top = margin;
  const double row_h = std::max(12.0, (height() - top - axis_h) / static_cast<double>(rows.size()));
  const double spacing = width / static_cast<double>(n - 1);
  auto x_of = [&](double v) { return chartX(settings_, d.min, d.max, v, left, width); };
  auto x_opt = [&](std::size_t i) { return x_of(optionValue(d, i)); };

  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Row& row = rows[r];
    const double y0 = top + r * row_h;
    const double plot_top = y0 + fm.height() + 2;
    const double plot_h = std::max(4.0, y0 + row_h - 4 - plot_top);
    auto y_of = [&](double v) { return plot_top + (1.0 - std::max(-1.0, std::min(1.0, v))) / 2.0 * plot_h; };
    const double zero = y_of(0.0);
    // Frame, vote scale -1..1, zero line.
    p.setPen(QPen(QColor(200, 200, 200), 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(QRectF(left, plot_top, width, plot_h));
    p.setPen(QPen(QColor(150, 150, 150), 1, Qt::DashLine));
    p.drawLine(QPointF(left, zero), QPointF(left + width, zero));
    p.setPen(QColor(110, 110, 110));
    p.drawText(QRectF(margin, plot_top - fm.height() / 2.0, left - margin - 2, fm.height()), Qt::AlignRight, "1");
    p.drawText(QRectF(margin, plot_top + plot_h - fm.height() / 2.0, left - margin - 2, fm.height()), Qt::AlignRight,
               "-1");
    // Vetoed options.
    if (row.vetoes && !d.vetoed.empty()) {
      for (std::size_t i = 0; i < n; ++i)
        if (d.vetoed[i]) p.fillRect(QRectF(x_opt(i) - spacing / 2, plot_top, spacing, plot_h), QColor(0, 0, 0, 60));
    }
    // The curve, filled to zero.
    const QColor c = row.faded ? QColor(row.color.red(), row.color.green(), row.color.blue(), 90) : row.color;
    QPainterPath curve;
    curve.moveTo(x_opt(0), zero);
    for (std::size_t i = 0; i < n; ++i) curve.lineTo(x_opt(i), y_of((*row.values)[i]));
    curve.lineTo(x_opt(n - 1), zero);
    QColor fill = c;
    fill.setAlpha(c.alpha() / 3);
    p.fillPath(curve, fill);
    QPolygonF line;
    for (std::size_t i = 0; i < n; ++i) line << QPointF(x_opt(i), y_of((*row.values)[i]));
    p.setPen(QPen(c, 1.6));
    p.drawPolyline(line);
    // Desired / best option: a triangle on the row's bottom edge.
    if (row.marker >= 0) {
      const double x = x_opt(row.marker), yb = plot_top + plot_h;
      QPolygonF tri;
      tri << QPointF(x, yb - 7) << QPointF(x - 4, yb) << QPointF(x + 4, yb);
      p.setPen(Qt::NoPen);
      p.setBrush(c.darker(140));
      p.drawPolygon(tri);
    }
    // The chosen command (interpolated) and the peak option.
    if (row.command && d.valid) {
      const double x = x_of(d.command);
      p.setPen(QPen(toQColor(settings_.command_color), 2));
      p.drawLine(QPointF(x, plot_top), QPointF(x, plot_top + plot_h));
      p.setBrush(toQColor(settings_.command_color));
      p.setPen(Qt::NoPen);
      p.drawEllipse(QPointF(x_opt(d.peak_index), y_of(d.smoothed[d.peak_index])), 3, 3);
    }
    p.setPen(row.faded ? QColor(140, 140, 140) : QColor(20, 20, 20));
    p.drawText(QRectF(left + 2, y0, width - 4, fm.height()), Qt::AlignLeft | Qt::AlignVCenter,
               fm.elidedText(row.title, Qt::ElideRight, static_cast<int>(width - 4)));
  }

  // Command axis: ends, centre and 0.
  const double ay = top + rows.size() * row_h;
  p.setPen(QColor(60, 60, 60));
  p.drawLine(QPointF(left, ay), QPointF(left + width, ay));
  std::vector<double> ticks{d.min, d.max, (d.min + d.max) / 2};
  if (d.min < 0 && d.max > 0) ticks.push_back(0.0);
  for (double v : ticks) {
    const double x = x_of(v);
    p.drawLine(QPointF(x, ay), QPointF(x, ay + 3));
    QString label = number(v);
    if (d.space == "turn" && v == d.max) label += " left";
    if (d.space == "turn" && v == d.min) label += " right";
    const double w = fm.horizontalAdvance(label);
    const double lx = std::max(0.0, std::min(x - w / 2, this->width() - w - 1.0));
    p.drawText(QPointF(lx, ay + 4 + fm.ascent()), label);
  }
  if (!d.unit.empty()) {
    const QString u = QString::fromStdString(d.space + " " + d.unit);
    p.drawText(QPointF(left + width / 4 - fm.horizontalAdvance(u) / 2.0, ay + 4 + fm.ascent()), u);
  }

  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ++paints_;
  paint_sum_ms_ += ms;
  paint_max_ms_ = std::max(paint_max_ms_, ms);
}

void VotesChart::paintGrid(QPainter& p) {
  const VotesChartData& d = data_;
  const QFontMetrics fm = p.fontMetrics();
  const ChartAxis &a0 = d.axes[0], &a1 = d.axes[1];
  const int margin = 6;
  const double left = margin + fm.horizontalAdvance("-1.0") + 6;
  const double top = margin + fm.height() + 4;
  const double width = std::max(10.0, this->width() - left - margin);
  p.setRenderHint(QPainter::SmoothPixmapTransform, false);  // every pair stays a sharp cell
  auto toImage = [](const GridImage& g) {
    QImage img(static_cast<int>(g.width), static_cast<int>(g.height), QImage::Format_RGB32);
    for (std::size_t r = 0; r < g.height; ++r)
      for (std::size_t c = 0; c < g.width; ++c)
        img.setPixel(static_cast<int>(c), static_cast<int>(r), toQColor(g.pixels[r * g.width + c]).rgb());
    return img;
  };

  // Each behavior's own votes (Figure 2 a, b) as a small image in a strip above the fused grid
  // and its title (a quarter of the height at most), its name and weight above it; stale ones faded.
  double strip = 0.0;
  const std::size_t nb = d.behaviors.size();
  const double room = this->height() - top - 2 * fm.height() - 10;
  if (nb > 0 && room > 120) {
    strip = std::min(70.0, room / 4.0);
    const double gap = 4.0, w = (this->width() - left - margin - gap * (nb - 1)) / static_cast<double>(nb);
    for (std::size_t b = 0; b < nb && w > 8; ++b) {
      const ChartBehavior& cb = d.behaviors[b];
      const double x = left + b * (w + gap);
      p.setOpacity(cb.active ? 1.0 : 0.35);
      p.setPen(QColor(20, 20, 20));
      const QString name = QString("%1 %2").arg(QString::fromStdString(cb.name)).arg(cb.weight, 0, 'f', 2);
      p.drawText(QRectF(x, margin, w, fm.height()), Qt::AlignLeft | Qt::AlignVCenter,
                 fm.elidedText(name, Qt::ElideRight, static_cast<int>(w)));
      const QRectF r(x, margin + fm.height() + 1, w, std::max(4.0, strip - fm.height() - 1));
      p.drawImage(r, toImage(gridImage(d, settings_, cb.votes, false)));
      p.setOpacity(1.0);
    }
    strip += 6.0;
  }

  const double grid_top = top + strip;
  const double height = std::max(10.0, this->height() - grid_top - 2 * fm.height() - 10);
  p.setPen(QColor(20, 20, 20));
  p.drawText(QRectF(left, margin + strip, width, fm.height()), Qt::AlignLeft | Qt::AlignVCenter,
             fm.elidedText(QString::fromStdString(gridTitle(d)), Qt::ElideRight, static_cast<int>(width)));

  // The fused grid, one pixel per pair.
  const QRectF area(left, grid_top, width, height);
  p.drawImage(area, toImage(gridImage(d, settings_)));
  p.setPen(QPen(QColor(120, 120, 120), 1));
  p.setBrush(Qt::NoBrush);
  p.drawRect(area);

  // Ticks: turn (across) at min, 0 and max, speed (up) at min, 0 and max.
  p.setPen(QColor(60, 60, 60));
  auto at = [&](double v0, double v1) { return gridPixel(d, settings_, v0, v1, left, grid_top, width, height); };
  std::vector<double> t0{a0.min, a0.max}, t1{a1.min, a1.max};
  if (a0.min < 0 && a0.max > 0) t0.push_back(0.0);
  if (a1.min < 0 && a1.max > 0) t1.push_back(0.0);
  const double below = grid_top + height;
  for (double v : t0) {
    const double x = at(v, a1.min).x;
    p.drawLine(QPointF(x, below), QPointF(x, below + 3));
    QString label = number(v);
    if (a0.name == "turn" && v == a0.max) label += " left";
    if (a0.name == "turn" && v == a0.min) label += " right";
    const double w = fm.horizontalAdvance(label);
    p.drawText(QPointF(std::max(0.0, std::min(x - w / 2, this->width() - w - 1.0)), below + 4 + fm.ascent()), label);
  }
  for (double v : t1) {
    const double y = at(a0.min, v).y;
    p.drawLine(QPointF(left - 3, y), QPointF(left, y));
    p.drawText(QRectF(0, y - fm.height() / 2.0, left - 4, fm.height()), Qt::AlignRight | Qt::AlignVCenter, number(v));
  }
  const QString names = QString::fromStdString(a0.name + (a0.unit.empty() ? "" : " " + a0.unit) + " across, " +
                                               a1.name + (a1.unit.empty() ? "" : " " + a1.unit) + " up");
  p.drawText(QRectF(left, below + 4 + fm.height(), width, fm.height()), Qt::AlignHCenter | Qt::AlignVCenter, names);

  // The command: a cross-hair over the whole grid and a ring around it (dark outline, so it
  // reads on every palette colour).
  command_pixel_ = QPointF(-1.0, -1.0);
  if (d.valid) {
    // On a pixel centre: the 1-px cross-hair stays crisp (not blended with its neighbours).
    const PixelPoint c = at(d.commands[0], d.commands[1]);
    const QPointF px(std::floor(c.x), std::floor(c.y)), cp(px.x() + 0.5, px.y() + 0.5);
    const QColor mc = toQColor(settings_.grid_marker_color);
    p.setPen(QPen(mc, 1));
    p.drawLine(QPointF(left, cp.y()), QPointF(left + width, cp.y()));
    p.drawLine(QPointF(cp.x(), grid_top), QPointF(cp.x(), grid_top + height));
    p.setPen(QPen(QColor(0, 0, 0), 3.5));
    p.drawEllipse(cp, 6, 6);
    p.setPen(QPen(mc, 1.5));
    p.drawEllipse(cp, 6, 6);
    command_pixel_ = px;
  }
}

}  // namespace damn_rviz
