#include "BenchmarkCharts.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QDir>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QImage>
#include <QPainter>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <memory>

namespace hbf::gui {

namespace {

QStringList heuristicsOf(const std::vector<bench::Trial>& rows) {
    QStringList out;
    for (const bench::Trial& r : rows)
        if (!out.contains(QString::fromStdString(r.heuristic)))
            out << QString::fromStdString(r.heuristic);
    return out;
}

bool isOf(const bench::Trial& r, const QString& heuristic) {
    return r.heuristic == heuristic.toStdString();
}

QChart* barChart(const QString& title, QBarSeries* series, const QStringList& categories,
                 const QString& yTitle, double yMax) {
    auto* chart = new QChart;
    chart->setTitle(title);
    // Tight margins: in a dock a few hundred pixels high the plot keeps most of the room.
    chart->setMargins(QMargins(2, 2, 2, 2));
    chart->layout()->setContentsMargins(0, 0, 0, 0);
    chart->addSeries(series);
    auto* x = new QBarCategoryAxis;
    x->append(categories);
    chart->addAxis(x, Qt::AlignBottom);
    series->attachAxis(x);
    auto* y = new QValueAxis;
    y->setRange(0, yMax > 0 ? yMax : 1);
    y->setTitleText(yTitle);
    y->applyNiceNumbers();
    chart->addAxis(y, Qt::AlignLeft);
    series->attachAxis(y);
    chart->legend()->setVisible(series->count() > 1);
    // At the right, the legend takes no height from a plot a dock high.
    chart->legend()->setAlignment(Qt::AlignRight);
    chart->setAnimationOptions(QChart::NoAnimation);
    return chart;
}

}  // namespace

QChart* makeSuccessChart(const std::vector<bench::Trial>& rows) {
    const QStringList hs = heuristicsOf(rows);
    auto* set = new QBarSet(QObject::tr("solved (%)"));
    for (const QString& h : hs) {
        int n = 0, ok = 0;
        for (const bench::Trial& r : rows) {
            if (!isOf(r, h)) continue;
            ++n;
            ok += r.success() ? 1 : 0;
        }
        *set << (n ? 100.0 * ok / n : 0.0);
    }
    auto* series = new QBarSeries;
    series->append(set);
    return barChart(
        QObject::tr("Success rate per heuristic (%n trial(s))", nullptr, int(rows.size())), series,
        hs, QObject::tr("% solved"), 100);
}

QChart* makeRuntimeChart(const std::vector<bench::Trial>& rows) {
    const QStringList hs = heuristicsOf(rows);
    double slowest = 0;
    for (const bench::Trial& r : rows)
        if (r.success()) slowest = std::max(slowest, r.timeS);
    const double width = slowest > 0 ? slowest / kRuntimeBins : 1.0;
    // Each bin is labelled by its upper edge in seconds (two significant digits), short enough
    // that ten labels fit under a chart a dock wide.
    QStringList bins;
    for (int b = 0; b < kRuntimeBins; ++b) bins << QString::number((b + 1) * width, 'g', 2);
    auto* series = new QBarSeries;
    double tallest = 0;
    for (const QString& h : hs) {
        std::vector<int> counts(kRuntimeBins, 0);
        for (const bench::Trial& r : rows) {
            if (!isOf(r, h) || !r.success()) continue;
            const int b = std::clamp(static_cast<int>(r.timeS / width), 0, kRuntimeBins - 1);
            ++counts[static_cast<std::size_t>(b)];
        }
        auto* set = new QBarSet(h);
        for (int c : counts) {
            *set << c;
            tallest = std::max(tallest, double(c));
        }
        series->append(set);
    }
    QChart* chart = barChart(QObject::tr("Runtime of the solved trials (s)"), series, bins,
                             QObject::tr("trials"), tallest);
    // Upright labels need a bin's width each; turned, ten fit under a chart 250 px wide.
    for (QAbstractAxis* axis : chart->axes(Qt::Horizontal)) axis->setLabelsAngle(-90);
    chart->legend()->setVisible(true);
    return chart;
}

QChart* makeVisitedChart(const std::vector<bench::Trial>& rows) {
    const QStringList hs = heuristicsOf(rows);
    auto* mean = new QBarSet(QObject::tr("mean"));
    auto* low = new QBarSet(QObject::tr("min"));
    auto* high = new QBarSet(QObject::tr("max"));
    double top = 0;
    for (const QString& h : hs) {
        double sum = 0;
        int n = 0;
        std::int64_t lo = 0, hi = 0;
        for (const bench::Trial& r : rows) {
            if (!isOf(r, h) || !r.success()) continue;
            lo = n == 0 ? r.visited : std::min(lo, r.visited);
            hi = n == 0 ? r.visited : std::max(hi, r.visited);
            sum += double(r.visited);
            ++n;
        }
        *low << double(lo);
        *mean << (n ? sum / n : 0.0);
        *high << double(hi);
        top = std::max(top, double(hi));
    }
    auto* series = new QBarSeries;
    series->append(low);
    series->append(mean);
    series->append(high);
    return barChart(QObject::tr("States visited by the solved trials"), series, hs,
                    QObject::tr("states"), top);
}

QStringList writeBenchmarkCharts(const std::vector<bench::Trial>& rows, const QString& dir,
                                 QSize size, QString* error) {
    QStringList written;
    if (!QDir().mkpath(dir)) {
        if (error) *error = QObject::tr("%1: cannot create the folder").arg(dir);
        return written;
    }
    const struct {
        const char* file;
        QChart* (*make)(const std::vector<bench::Trial>&);
    } charts[] = {{"benchmark-success.png", &makeSuccessChart},
                  {"benchmark-runtime.png", &makeRuntimeChart},
                  {"benchmark-visited.png", &makeVisitedChart}};
    for (const auto& c : charts) {
        QGraphicsScene scene;
        QChart* chart = c.make(rows);
        scene.addItem(chart);  // the scene owns it
        chart->resize(size);
        scene.setSceneRect(QRectF(QPointF(0, 0), size));
        QImage image(size, QImage::Format_ARGB32);
        image.fill(Qt::white);
        {
            QPainter painter(&image);
            painter.setRenderHint(QPainter::Antialiasing);
            scene.render(&painter, QRectF(QPointF(0, 0), size), QRectF(QPointF(0, 0), size));
        }
        const QString file = QDir(dir).filePath(QString::fromLatin1(c.file));
        if (!image.save(file, "PNG")) {
            if (error) *error = QObject::tr("%1: cannot write the chart").arg(file);
            return written;
        }
        written << file;
    }
    return written;
}

}  // namespace hbf::gui
