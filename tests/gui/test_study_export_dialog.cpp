// The export dialog (ExportDialog.h): width and height in a unit with dpi and scale give the
// asked PNG pixels and PDF page; the format follows the choice (the name's extension
// changes with it); the choices are remembered. The pictures are also rendered back for
// a look: the SVG through QSvgRenderer into a PNG, the PDF with pdftoppm when present.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QImage>
#include <QLineEdit>
#include <QMessageBox>
#include <QPainter>
#include <QSpinBox>
#include <QStandardPaths>
#include <QSvgRenderer>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>

#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"
#include "StudyWorkstation.h"
#include "WorkstationDriver.h"
#include "gui/ExportDialog.h"
#include "gui/MainWindow.h"
#include "gui/SessionController.h"
#include "gui/StudyDocument.h"

namespace spinscape {
namespace {

namespace fs = std::filesystem;
using testing::waitUntil;

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

unsigned be32(const std::string& s, std::size_t at) {
    return (static_cast<unsigned char>(s[at]) << 24) | (static_cast<unsigned char>(s[at + 1]) << 16) |
           (static_cast<unsigned char>(s[at + 2]) << 8) | static_cast<unsigned char>(s[at + 3]);
}

TEST(StudyExportDialog, SizeUnitDpiAndScaleGiveTheAskedPicturesAndAreRemembered) {
    QStandardPaths::setTestModeEnabled(true);
    const fs::path root = spinscape::testing::scratchFolder("export-dialog");
    const fs::path study = root / "roll.json";
    std::ofstream(study) << R"({"format": "spinscape-session", "version": 1, "title": "export",
      "runs": [{"id": "roll", "type": "continue", "model": "alflex", "free": "delta_a=-20:20",
                "set": {"delta_e": 7}, "start": "trivial", "both": true,
                "outputs": {"output": "roll-branches.csv", "special": "roll-special.json"}}],
      "figures": [{"id": "roll-p", "type": "branch-plot", "run": "roll", "x": "delta_a", "y": "p",
                   "title": "roll rate"}], "view": {"plot": "roll-p"}})";
    spinscape::testing::StudyWorkstation w;
    auto& window = w.window;
    auto& document = w.document;
    ASSERT_TRUE(w.openAndWait(study));

    const QString png_path = QString::fromStdString((root / "figure.svg").string());
    {
        app::ExportDialog d(&window, QStringLiteral("plot"), {app::ImageFormat::Svg, app::ImageFormat::Pdf, app::ImageFormat::Png},
                            png_path, 800, 600);
        d.pathEdit()->setText(png_path);
        d.formatBox()->setCurrentText(QStringLiteral("PNG"));
        EXPECT_TRUE(d.path().endsWith(QLatin1String("figure.png"))) << d.path().toStdString();
        d.unitBox()->setCurrentText(QStringLiteral("mm"));
        d.widthBox()->setValue(100.0);
        d.heightBox()->setValue(50.0);
        d.dpiBox()->setValue(200);
        d.scaleBox()->setValue(1.5);
        const auto o = d.options();
        // 100 mm at 200 dpi = 787.4 px, 50 mm = 393.7 px; the scale multiplies the pixels.
        EXPECT_EQ(o.width, 787);
        EXPECT_EQ(o.height, 394);
        ASSERT_EQ(document.exportPlot(d.path(), d.filter(), o), "");
        const std::string png = readAll(d.path().toStdString());
        ASSERT_GT(png.size(), 24u);
        EXPECT_EQ(be32(png, 16), static_cast<unsigned>(std::lround(787 * 1.5)));
        EXPECT_EQ(be32(png, 20), static_cast<unsigned>(std::lround(394 * 1.5)));
        d.remember();
    }
    {
        // Remembered; a PDF of the same physical size is 283.5 x 141.7 pt.
        app::ExportDialog d(&window, QStringLiteral("plot"), {app::ImageFormat::Svg, app::ImageFormat::Pdf, app::ImageFormat::Png},
                            QStringLiteral("plot.svg"), 800, 600);
        EXPECT_EQ(d.formatBox()->currentText(), QStringLiteral("PNG"));
        EXPECT_EQ(d.unitBox()->currentText(), QStringLiteral("mm"));
        EXPECT_EQ(d.widthBox()->value(), 100.0);
        EXPECT_EQ(d.dpiBox()->value(), 200);
        EXPECT_EQ(d.scaleBox()->value(), 1.5);
        EXPECT_TRUE(d.path().endsWith(QLatin1String("figure.png")));
        d.formatBox()->setCurrentText(QStringLiteral("PDF"));
        EXPECT_TRUE(d.path().endsWith(QLatin1String("figure.pdf")));
        EXPECT_FALSE(d.scaleBox()->isEnabled());
        ASSERT_EQ(document.exportPlot(d.path(), d.filter(), d.options()), "");
        const std::string pdf = readAll(d.path().toStdString());
        std::smatch m;
        ASSERT_TRUE(std::regex_search(pdf, m, std::regex(R"(/MediaBox\s*\[\s*0\s+0\s+([0-9.]+)\s+([0-9.]+)\s*\])")));
        EXPECT_NEAR(std::stod(m[1]), 100.0 / 25.4 * 72.0, 1.0);
        EXPECT_NEAR(std::stod(m[2]), 50.0 / 25.4 * 72.0, 1.0);
        // The same name with a disagreeing type is still refused by the document.
        EXPECT_NE(document.exportPlot(d.path(), QStringLiteral("SVG (*.svg)"), d.options()), "");
        d.formatBox()->setCurrentText(QStringLiteral("SVG"));
        d.unitBox()->setCurrentText(QStringLiteral("px"));
        d.widthBox()->setValue(900);
        d.heightBox()->setValue(500);
        ASSERT_EQ(document.exportPlot(d.path(), d.filter(), d.options()), "");
        // For a look: the SVG drawn by Qt's SVG renderer.
        QSvgRenderer svg(d.path());
        ASSERT_TRUE(svg.isValid());
        QImage image(900, 500, QImage::Format_ARGB32);
        image.fill(Qt::white);
        QPainter painter(&image);
        svg.render(&painter);
        painter.end();
        const fs::path look = fs::path(SPINSCAPE_BINARY_DIR) / "study-export-svg.png";
        EXPECT_TRUE(image.save(QString::fromStdString(look.string())));
        // Not blank: the curves and text put dark pixels on it.
        int dark = 0;
        for (int y = 0; y < image.height(); y += 2)
            for (int x = 0; x < image.width(); x += 2) dark += qGray(image.pixel(x, y)) < 128;
        EXPECT_GT(dark, 200);
    }
    // The PDF drawn by poppler, when installed (a look, not a dependency).
    const fs::path pdf = root / "figure.pdf";
    const fs::path look = fs::path(SPINSCAPE_BINARY_DIR) / "study-export-pdf";
    if (std::system("command -v pdftoppm > /dev/null 2>&1") == 0) {
        EXPECT_EQ(std::system(("pdftoppm -png -r 144 -singlefile '" + pdf.string() + "' '" + look.string() + "'").c_str()), 0);
    }
}

}  // namespace
}  // namespace spinscape
