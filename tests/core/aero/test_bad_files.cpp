// Bad model files: every error class names the file, the JSON path or CSV line, and the problem.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "spinscape/core/Error.h"
#include "spinscape/core/aircraft/AircraftLoader.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"

using namespace spinscape::core;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

class BadFiles : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = spinscape::testing::scratchFolder("aero_bad_files");
        for (const auto& e : fs::directory_iterator(fs::path(SPINSCAPE_RESOURCE_DIR) / "models" / "f111a"))
            fs::copy_file(e.path(), dir_ / e.path().filename());
        std::ifstream in(dir_ / "f111a.json");
        in >> doc_;
    }
    void TearDown() override { fs::remove_all(dir_); }

    /// Writes doc_ and loads it; returns the InputError message ("" if it loaded).
    std::string loadError() {
        std::ofstream(dir_ / "f111a.json") << doc_.dump(2);
        try {
            last_ = loadAircraftData(dir_ / "f111a.json");
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    }
    /// Replaces line `line` (1-based) of a CSV file.
    void setLine(const std::string& file, int line, const std::string& text) {
        std::ifstream in(dir_ / file);
        std::vector<std::string> lines;
        for (std::string l; std::getline(in, l);) lines.push_back(l);
        lines.at(static_cast<size_t>(line) - 1) = text;
        std::ofstream out(dir_ / file);
        for (const auto& l : lines) out << l << "\n";
    }
    /// The line with its first cell replaced (via a stream: GCC 12 at -O3 warns falsely
    /// about string concatenation here, -Werror=restrict).
    static std::string withFirstCell(const std::string& line, const std::string& cell) {
        std::ostringstream o;
        o << cell << line.substr(line.find(','));
        return o.str();
    }
    /// The line with its cells after the first replaced by one value.
    static std::string withValue(const std::string& line, const std::string& value) {
        std::ostringstream o;
        o << line.substr(0, line.find(',')) << ',' << value;
        return o.str();
    }
    std::string line(const std::string& file, int n) {
        std::ifstream in(dir_ / file);
        std::string l;
        for (int i = 0; i < n; ++i) std::getline(in, l);
        return l;
    }

    fs::path dir_;
    json doc_;
    AircraftData last_;
};

#define EXPECT_ERROR_HAS(message, ...)                                                  \
    do {                                                                                \
        const std::string m_ = (message);                                               \
        EXPECT_FALSE(m_.empty()) << "the file loaded";                                  \
        for (const char* part : {__VA_ARGS__}) EXPECT_NE(m_.find(part), std::string::npos) << m_; \
    } while (0)

}  // namespace

TEST_F(BadFiles, TheUnmodifiedCopyLoads) { EXPECT_EQ(loadError(), ""); }

TEST_F(BadFiles, MissingTable) {
    doc_["aerodynamics"]["tables"].erase("Cnda");
    EXPECT_ERROR_HAS(loadError(), "f111a.json: /aerodynamics/coefficients/Cn/1/table", "'Cnda' is not defined", "missing table");
}

TEST_F(BadFiles, ExtraTable) {
    doc_["aerodynamics"]["tables"]["Cspare"] = {{"file", "Cx.csv"}, {"axes", {"alpha"}}};
    const std::string m = loadError();
    // The file's value column is Cx, so naming it Cspare is caught first; point it at a copy.
    EXPECT_ERROR_HAS(m, "Cx.csv: line 1", "the value column is 'Cx'");
    std::ofstream(dir_ / "Cspare.csv") << "alpha[deg],Cspare[1]\n0,1\n10,2\n";
    doc_["aerodynamics"]["tables"]["Cspare"]["file"] = "Cspare.csv";
    EXPECT_ERROR_HAS(loadError(), "f111a.json: /aerodynamics/tables/Cspare", "extra table");
}

TEST_F(BadFiles, MissingCoefficient) {
    doc_["aerodynamics"]["coefficients"].erase("Cz");
    doc_["aerodynamics"]["tables"].erase("Cz");
    doc_["aerodynamics"]["tables"].erase("Czde");
    EXPECT_ERROR_HAS(loadError(), "/aerodynamics/coefficients", "missing coefficient 'Cz'");
}

TEST_F(BadFiles, NonMonotonicAxis) {
    // Cx.csv line 4 is alpha = 0; make it 7 so it exceeds the next node (5).
    const std::string l = line("Cx.csv", 4);
    setLine("Cx.csv", 4, withFirstCell(l, "7"));
    EXPECT_ERROR_HAS(loadError(), "Cx.csv: line 5", "axis alpha is not strictly increasing", "/aerodynamics/tables/Cx");
    // In a matrix file the column nodes are on the header line.
    std::string h = line("Cn_alpha_beta.csv", 1);
    h.replace(h.find(",-30,"), 5, ",-45,");
    setLine("Cn_alpha_beta.csv", 1, h);
    setLine("Cx.csv", 4, l);
    EXPECT_ERROR_HAS(loadError(), "Cn_alpha_beta.csv: line 1", "axis beta is not strictly increasing");
}

TEST_F(BadFiles, NonUniformAxisWhenDeclaredUniform) {
    const std::string l = line("Cz.csv", 6);  // alpha = 15
    setLine("Cz.csv", 6, withFirstCell(l, "14"));
    EXPECT_ERROR_HAS(loadError(), "Cz.csv: line 6", "axis alpha is not uniform", "uniform_axes");
    // Non-uniform axes are allowed when uniformity is not declared.
    doc_["aerodynamics"]["uniform_axes"] = false;
    EXPECT_EQ(loadError(), "");
}

TEST_F(BadFiles, WrongDimensions) {
    // A matrix row with a missing value.
    std::string l = line("Cm_alpha_beta.csv", 7);
    setLine("Cm_alpha_beta.csv", 7, l.substr(0, l.rfind(',')));
    EXPECT_ERROR_HAS(loadError(), "Cm_alpha_beta.csv: line 7", "wrong number of cells: 9 instead of 10");
    setLine("Cm_alpha_beta.csv", 7, l);
    // A 1-D file declared with two axes.
    doc_["aerodynamics"]["tables"]["Cmq"]["axes"] = {"alpha", "beta"};
    EXPECT_ERROR_HAS(loadError(), "Cmq.csv: line 1", "header has 2 columns; a table of 2 axes needs 3");
    // A 2-D matrix declared with one axis.
    doc_["aerodynamics"]["tables"]["Cmq"]["axes"] = {"alpha"};
    doc_["aerodynamics"]["tables"]["Cm"]["axes"] = {"alpha"};
    EXPECT_ERROR_HAS(loadError(), "Cm_alpha_beta.csv: line 1", "matrix table has 2 axes but the model declares 1");
    // A long-form 2-D table with a grid point missing.
    doc_["aerodynamics"]["tables"]["Cm"]["axes"] = {"alpha", "beta"};
    std::ofstream(dir_ / "Cmde.csv") << "alpha[deg],beta[deg],Cmde[1/deg]\n0,-5,1\n0,5,1\n10,-5,1\n";
    doc_["aerodynamics"]["tables"]["Cmde"]["axes"] = {"alpha", "beta"};
    EXPECT_ERROR_HAS(loadError(), "Cmde.csv: line 4", "the grid needs 4 rows");
}

TEST_F(BadFiles, NanInfinityAndNonNumbers) {
    const std::string l = line("Cyp.csv", 3);
    setLine("Cyp.csv", 3, withValue(l, "nan"));
    EXPECT_ERROR_HAS(loadError(), "Cyp.csv: line 3", "'nan' is not a finite number");
    setLine("Cyp.csv", 3, withValue(l, "inf"));
    EXPECT_ERROR_HAS(loadError(), "Cyp.csv: line 3", "'inf' is not a finite number");
    setLine("Cyp.csv", 3, withValue(l, "0.12x"));
    EXPECT_ERROR_HAS(loadError(), "Cyp.csv: line 3", "'0.12x' is not a number");
    setLine("Cyp.csv", 3, l);
    doc_["mass"]["Ix"] = "50000";
    EXPECT_ERROR_HAS(loadError(), "f111a.json: /mass/Ix", "expected a number");
}

TEST_F(BadFiles, UnknownUnit) {
    setLine("Clp.csv", 1, "alpha[degs],Clp[1/rad]");
    EXPECT_ERROR_HAS(loadError(), "Clp.csv: line 1", "unknown unit 'degs' for alpha");
    setLine("Clp.csv", 1, "alpha[deg],Clp[per rad]");
    EXPECT_ERROR_HAS(loadError(), "Clp.csv: line 1", "unknown unit 'per rad' for the values");
    setLine("Clp.csv", 1, "alpha[deg],Clp[1/rad]");
    doc_["units"]["length"] = "furlong";
    EXPECT_ERROR_HAS(loadError(), "f111a.json: /units/length", "unknown unit 'furlong'");
    doc_["units"]["length"] = "ft";
    // A control derivative table given as nondimensional does not fit its factor.
    setLine("Clda.csv", 1, "alpha[deg],Clda[1]");
    EXPECT_ERROR_HAS(loadError(), "/aerodynamics/coefficients/Cl/1", "control derivative needs values per deg or per rad");
}

TEST_F(BadFiles, UnknownKeysAreWarningsWithTheirPath) {
    doc_["aerodynamics"]["interpolaton"] = "linear";
    doc_["mass"]["Iyy"] = 1.0;
    doc_["_comment"] = "ignored";
    EXPECT_EQ(loadError(), "");
    ASSERT_EQ(last_.warnings.size(), 2u);
    EXPECT_NE(last_.warnings[0].find("f111a.json: /mass/Iyy: unknown key 'Iyy'"), std::string::npos) << last_.warnings[0];
    EXPECT_NE(last_.warnings[1].find("/aerodynamics/interpolaton"), std::string::npos) << last_.warnings[1];
}

TEST_F(BadFiles, MissingFiles) {
    fs::remove(dir_ / "Cnr.csv");
    EXPECT_ERROR_HAS(loadError(), "Cnr.csv: cannot open the table file", "/aerodynamics/tables/Cnr");
    try {
        loadAircraftData(dir_ / "nothere.json");
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("nothere.json: cannot open"), std::string::npos);
    }
}

TEST_F(BadFiles, JsonSyntaxErrorNamesLineAndColumn) {
    std::ofstream(dir_ / "f111a.json") << "{\n  \"format\": \"spinscape-model\",\n  \"version\": 1,,\n}\n";
    try {
        loadAircraftData(dir_ / "f111a.json");
        ADD_FAILURE();
    } catch (const InputError& e) {
        // The whole path, so that a user with several copies of a model knows which one.
        // One JSON reader for every file kind: PATH:LINE:COLUMN, the form editors jump to.
        const std::string where = (dir_ / "f111a.json").string() + ":3:16: malformed JSON";
        EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
}

TEST_F(BadFiles, HostileTablesAndKeys) {
    // A number cut short by a truncated file ("35,0.") is an error, not 0.
    const std::string l = line("Cyp.csv", 3);
    setLine("Cyp.csv", 3, withValue(l, "0."));
    EXPECT_ERROR_HAS(loadError(), "Cyp.csv: line 3", "'0.' is not a number");
    setLine("Cyp.csv", 3, withValue(l, "0x10"));
    EXPECT_ERROR_HAS(loadError(), "Cyp.csv: line 3", "'0x10' is not a number");
    setLine("Cyp.csv", 3, l);
    // Table paths leaving the model's folder are refused.
    doc_["aerodynamics"]["tables"]["Cyp"]["file"] = "../../../../etc/passwd";
    EXPECT_ERROR_HAS(loadError(), "/aerodynamics/tables/Cyp/file", "outside the model file's folder");
    // A table that is a FIFO would block forever: refused.
    doc_["aerodynamics"]["tables"]["Cyp"]["file"] = "Cyp.csv";
    fs::remove(dir_ / "Cyp.csv");
    ASSERT_EQ(::mkfifo((dir_ / "Cyp.csv").c_str(), 0600), 0);
    EXPECT_ERROR_HAS(loadError(), "Cyp.csv", "FIFO");
    // A duplicate key hid a typo before (nlohmann keeps the last silently).
    std::ofstream(dir_ / "f111a.json") << R"({"format": "spinscape-model", "format": "x"})";
    try {
        loadAircraftData(dir_ / "f111a.json");
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/format: duplicate key 'format'"), std::string::npos) << e.what();
    }
}

TEST_F(BadFiles, NegativeNozzleDeflectionIsRefused) {
    doc_["propulsion"]["max_deflection"] = -5.0;
    EXPECT_ERROR_HAS(loadError(), "/propulsion/max_deflection", "must be >= 0");
}

TEST_F(BadFiles, HeaderAndValueChecks) {
    doc_["version"] = 2;
    EXPECT_ERROR_HAS(loadError(), "f111a.json: /version", "version 2 is not readable");
    doc_["version"] = 1;
    doc_["kind"] = "equations";
    EXPECT_ERROR_HAS(loadError(), "/kind", "not an aircraft model");
    doc_["kind"] = "aircraft";
    doc_["mass"].erase("Iz");
    EXPECT_ERROR_HAS(loadError(), "f111a.json: /mass", "missing required key 'Iz'");
    doc_["mass"]["Iz"] = -5.0;
    EXPECT_ERROR_HAS(loadError(), "/mass/Iz", "must be positive");
    doc_["mass"]["Iz"] = 351500.0;
    doc_["aerodynamics"]["interpolation"] = "cubic";
    EXPECT_ERROR_HAS(loadError(), "/aerodynamics/interpolation", "unknown interpolation 'cubic'");
    doc_["aerodynamics"]["interpolation"] = "monotone";
    doc_["aerodynamics"]["coefficients"]["Cm"][2]["times"] = "q";
    EXPECT_ERROR_HAS(loadError(), "/aerodynamics/coefficients/Cm/2/times", "unknown factor 'q'");
    doc_["aerodynamics"]["coefficients"]["Cm"][2]["times"] = "q_hat";
    doc_["aerodynamics"]["tables"]["Cmq"]["axes"] = {"mach"};
    EXPECT_ERROR_HAS(loadError(), "/aerodynamics/tables/Cmq/axes/0", "unknown table variable 'mach'");
    doc_["aerodynamics"]["tables"]["Cmq"]["axes"] = {"beta"};
    EXPECT_ERROR_HAS(loadError(), "Cmq.csv: line 1", "axis 1 is 'alpha' but the model declares 'beta'");
    doc_["aerodynamics"]["tables"]["Cmq"]["axes"] = {"alpha"};
    doc_["atmosphere"] = {{"model", "constant"}};
    EXPECT_ERROR_HAS(loadError(), "/atmosphere", "missing required key 'density'");
    doc_["atmosphere"] = {{"model", "isa"}};
    EXPECT_EQ(loadError(), "");
}
