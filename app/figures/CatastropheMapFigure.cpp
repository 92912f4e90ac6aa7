// The catastrophe map figures (seed 000, BACTM figs 5.6-5.7; issue 12 item 6) from the
// surface JSON of a `map` run with --counts. 2-D: the control plane as a QCustomPlot colour
// map of the equilibrium counts found by direct solves at the grid nodes (no interpolation,
// so a region's shade ends at its nodes), the fold (LP) and Hopf (HB) curves of the
// two-parameter continuation over it, every region labelled with its number of equilibria
// and of stable ones, and the codimension-two points marked. 3-D: CatastropheMapScene.
#include <QPen>
#include <algorithm>
#include <cmath>
#include <qcustomplot.h>

#include "figures/FigureSupport.h"
#include "figures/Figures.h"
#include "figures/SurfaceFigures.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/io/AtomicFile.h"
#include "spinscape/render/OffscreenRenderer.h"
#include "spinscape/render/Png.h"
#include "spinscape/render/SurfaceFraming.h"
#include "spinscape/widgets/PlotPanel.h"

namespace spinscape::app::figures {

namespace fs = std::filesystem;
using core::InputError;
using nlohmann::json;

namespace {

QColor qcolor(const render::Rgb& c) {
    return QColor::fromRgbF(static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b));
}

QString axisTitle(const json& axis) {
    const std::string name = axis.at("name").get<std::string>(), unit = axis.value("unit", "");
    return QString::fromStdString(unit.empty() || unit == "1" ? name : name + " [" + unit + "]");
}

/// Regions of fewer nodes than this are shaded but not labelled (slivers along a curve).
int minLabelNodes(const render::CountGridData& g) {
    return std::max(3, static_cast<int>(g.parameter1.size() * g.parameter2.size() / 200));
}

/// Which side of the label its anchor (the region's deepest node) is on: a label near an
/// edge of the plane grows away from that edge, so it stays inside the axis rectangle
/// (centred labels at an edge node were cut in half, issue 12).
Qt::Alignment labelAlignment(const render::CountGridData& g, const render::CountRegion& r) {
    const double u = (r.parameter1 - g.parameter1.front()) / (g.parameter1.back() - g.parameter1.front());
    const double v = (r.parameter2 - g.parameter2.front()) / (g.parameter2.back() - g.parameter2.front());
    const Qt::Alignment h = u < 0.3 ? Qt::AlignLeft : u > 0.7 ? Qt::AlignRight : Qt::AlignHCenter;
    const Qt::Alignment w = v < 0.15 ? Qt::AlignBottom : v > 0.85 ? Qt::AlignTop : Qt::AlignVCenter;
    return h | w;
}

json regionsJson(const render::CountGridData& g) {
    json out = json::array();
    const int min_nodes = minLabelNodes(g);
    for (const auto& r : render::countRegions(g))
        out.push_back({{"count", r.count}, {"stable", r.stable}, {"nodes", r.nodes},
                       {"parameter1", r.parameter1}, {"parameter2", r.parameter2},
                       {"labelled", r.nodes >= min_nodes}, {"text", render::regionText(r)}});
    return out;
}

void writeRegions(const render::CountGridData& g, const fs::path& png) {
    fs::path file = png;
    file.replace_extension(".regions.json");
    core::writeFileAtomically(file, json{{"regions", regionsJson(g)}}.dump(1) + "\n");
}

render::OffscreenRenderer& mapRenderer() {
    static render::OffscreenRenderer instance;
    return instance;
}

}  // namespace

void plotCatastropheMap(widgets::PlotPanel& panel, const json& doc, const std::string& title) {
    const render::CountGridData g = countGrid(doc, "surface");
    const json& m = doc["catastrophe_map"];
    const auto nx = static_cast<int>(g.parameter1.size()), ny = static_cast<int>(g.parameter2.size());
    panel.clear();
    QCustomPlot* plot = panel.plot();
    auto* map = new QCPColorMap(plot->xAxis, plot->yAxis);
    map->data()->setSize(nx, ny);
    map->data()->setRange(QCPRange(g.parameter1.front(), g.parameter1.back()),
                          QCPRange(g.parameter2.front(), g.parameter2.back()));
    int top = 1;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const int c = g.counts[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)];
            top = std::max(top, c);
            map->data()->setCell(i, j, std::max(c, 0));
        }
    QCPColorGradient gradient;  // count k maps to exactly countColor(k)
    gradient.setLevelCount(top + 1);
    gradient.setColorInterpolation(QCPColorGradient::ciRGB);
    for (int k = 0; k <= top; ++k) gradient.setColorStopAt(double(k) / top, qcolor(render::countColor(k)));
    map->setGradient(gradient);
    map->setDataRange(QCPRange(0, top));
    map->setInterpolate(false);
    map->setTightBoundary(false);
    map->removeFromLegend();
    std::vector<int> present;
    for (const auto& row : g.counts)
        for (int c : row)
            if (c >= 0 && std::find(present.begin(), present.end(), c) == present.end()) present.push_back(c);
    std::sort(present.begin(), present.end());
    for (int c : present)
        panel.addLegendEntry(QString("%1 %2").arg(c).arg(c == 1 ? "equilibrium" : "equilibria"),
                             qcolor(render::countColor(c)), Qt::SolidLine, widgets::Marker::Square);
    bool lp = false, hb = false;
    for (const auto& c : m.value("curves", json::array())) {
        widgets::PlotSeries s;
        const std::string type = c.value("type", "LP");
        s.x = c.at("parameter1").get<std::vector<double>>();
        s.y = c.at("parameter2").get<std::vector<double>>();
        s.color = qcolor(render::curveColor(type));
        s.pen_style = type == "HB" ? Qt::DashLine : Qt::SolidLine;
        s.in_legend = false;
        (type == "HB" ? hb : lp) = true;
        panel.addSeries(s);
    }
    if (lp) panel.addLegendEntry("LP: fold curve", qcolor(render::curveColor("LP")), Qt::SolidLine);
    if (hb) panel.addLegendEntry("HB: Hopf curve", qcolor(render::curveColor("HB")), Qt::DashLine);
    // Codimension-two points of the curves at their (parameter 1, parameter 2).
    const std::string p1 = m.at("parameter1").at("name").get<std::string>();
    const std::string p2 = m.at("parameter2").at("name").get<std::string>();
    std::vector<std::string> kinds;
    for (const auto& c : m.value("curves", json::array()))
        for (const auto& sp : c.value("special_points", json::array())) {
            const std::string type = sp.value("type", "");
            if (type != "CP" && type != "BT" && type != "GH" && type != "ZH") continue;
            const json& p = sp.value("parameters_display", json::object());
            const auto x = displayValue(p, p1), y = displayValue(p, p2);
            if (!x || !y) continue;
            widgets::PlotSeries s;
            s.x = {*x};
            s.y = {*y};
            s.markers_only = true;
            s.marker = widgets::Marker::Diamond;
            s.marker_size = 9;
            s.color = QColor(150, 0, 150);
            s.in_legend = false;
            panel.addSeries(s);
            auto* text = new QCPItemText(plot);
            text->position->setCoords(s.x[0], s.y[0]);
            text->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
            text->setText(QString::fromStdString(" " + type));
            text->setColor(s.color);
            text->setFont(QFont(text->font().family(), 10, QFont::Bold));
            if (std::find(kinds.begin(), kinds.end(), type) == kinds.end()) kinds.push_back(type);
        }
    for (const auto& k : kinds)
        panel.addLegendEntry(QString::fromStdString(k + ": codimension-two point"), QColor(150, 0, 150), Qt::SolidLine,
                             widgets::Marker::Diamond);
    const int min_nodes = minLabelNodes(g);
    for (const auto& r : render::countRegions(g)) {
        if (r.nodes < min_nodes) continue;
        auto* text = new QCPItemText(plot);
        text->position->setCoords(r.parameter1, r.parameter2);
        text->setPositionAlignment(labelAlignment(g, r));
        text->setText(QString("%1 eq. (%2 stable)").arg(r.count).arg(r.stable));
        text->setBrush(QBrush(QColor(255, 255, 255, 200)));
        text->setPadding(QMargins(3, 1, 3, 1));
    }
    plot->xAxis->setRange(g.parameter1.front(), g.parameter1.back());
    plot->yAxis->setRange(g.parameter2.front(), g.parameter2.back());
    panel.setAxisLabels(axisTitle(m.at("parameter1")), axisTitle(m.at("parameter2")));
    panel.setTitle(QString::fromStdString(title.empty() ? "catastrophe map: equilibria (stable) per region" : title));
    plot->legend->setVisible(true);
    // Beside the map, not in it: inside the axis rectangle the legend covered a region's
    // label in the GUI's window (issue 12).
    panel.placeLegendOutside();
    plot->replot();
}

render::Scene catastropheMapScene(const json& doc, const std::string& at, const render::SurfaceSceneOptions& options) {
    render::SurfaceSceneData data = surfaceData(doc, at);
    addSurfaceDetails(doc, data);
    const render::CountGridData g = countGrid(doc, at);
    return render::makeCatastropheMapScene(data, g, options, minLabelNodes(g));
}

FigureFiles drawCatastropheMap(const core::Session& session, const core::SessionFigure& figure,
                               const fs::path& output_dir) {
    ensureQtApplication();
    const fs::path source = runOutput(session, runOf(figure), "output", output_dir, where(figure));
    const json doc = readSurfaceJson(source);
    const render::CountGridData g = countGrid(doc, where(figure) + ": " + source.string());
    widgets::PlotPanel panel;
    plotCatastropheMap(panel, doc, stringField(figure, "title"));
    // One regions file beside the plot, whichever formats the figure writes.
    const std::vector<fs::path> files = savePlot(panel, figure, output_dir);
    writeRegions(g, files.front());
    return FigureFiles(files.begin(), files.end());
}

FigureFiles drawCatastropheMap3d(const core::Session& session, const core::SessionFigure& figure,
                                 const fs::path& output_dir) {
    const auto [w, h] = figureSize(figure);
    const fs::path source = runOutput(session, runOf(figure), "output", output_dir, where(figure));
    const json doc = readSurfaceJson(source);
    const std::string at = where(figure) + ": " + source.string();
    const auto scene = catastropheMapScene(doc, at, surfaceOptions(figure));
    const auto camera = render::fitCameraToScene(
        scene, render::cameraForCatastropheMap(numberField(figure, "azimuth", 45.0), numberField(figure, "elevation", 34.0)),
        w, h);
    const fs::path file = figureFile(figure, output_dir);
    render::writePng(mapRenderer().render(scene, camera, w, h), file);
    writeRegions(countGrid(doc, at), file);
    return {file};
}

}  // namespace spinscape::app::figures
