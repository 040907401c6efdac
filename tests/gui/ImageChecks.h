#pragma once

// Pixel checks shared by the GUI tests: is a frame drawn, and did it change.

#include <QImage>
#include <QSet>

#include <utility>

namespace hbf::gui::test {

// Share of the pixels sampled every 4th row and column that differ between two frames (1 when
// their sizes differ).
inline double frameDifference(const QImage& a, const QImage& b) {
    if (a.size() != b.size()) return 1.0;
    int n = 0, d = 0;
    for (int y = 0; y < a.height(); y += 4) {
        for (int x = 0; x < a.width(); x += 4) {
            ++n;
            d += a.pixel(x, y) != b.pixel(x, y) ? 1 : 0;
        }
    }
    return n ? double(d) / n : 0.0;
}

// On a grid of `step` pixels: how many colours are seen, and the share of samples that differ
// from the top-left corner (the background).
inline std::pair<int, double> colourStats(const QImage& image, int step) {
    QSet<QRgb> colours;
    int n = 0, notBackground = 0;
    const QRgb background = image.pixel(0, 0);
    for (int y = 0; y < image.height(); y += step) {
        for (int x = 0; x < image.width(); x += step) {
            colours.insert(image.pixel(x, y));
            ++n;
            notBackground += image.pixel(x, y) != background;
        }
    }
    return {int(colours.size()), n ? double(notBackground) / n : 0.0};
}

}  // namespace hbf::gui::test
