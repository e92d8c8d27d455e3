// ParaView output: a .vtu written from plain arrays is read back by a small XML scan that checks
// VTK's UnstructuredGrid layout (piece sizes, array names, components and value counts, the
// values themselves, connectivity, offsets, cell types), and a VtuSeries' .pvd lists its frames.
// When python3 has the vtk module, VTK's own reader opens the file too (skipped otherwise).
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "fe_head/mesh.hpp"
#include "fe_head/mesh_io/vtu_writer.hpp"

namespace crushpad::fe::mesh_io {
namespace {

namespace fs = std::filesystem;

std::string error_of(auto&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

std::string slurp(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

fs::path fresh_dir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("crushpad_test_vtu_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

int count(const std::string& text, const std::string& part) {
    int n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
    return n;
}

// Attributes of the tag that starts at `open` ('<').
std::map<std::string, std::string> attributes(const std::string& xml, std::size_t open) {
    std::map<std::string, std::string> out;
    const std::size_t close = xml.find('>', open);
    std::size_t i = xml.find(' ', open);
    while (i < close) {
        const std::size_t eq = xml.find('=', i);
        if (eq == std::string::npos || eq > close) break;
        const std::size_t q1 = xml.find('"', eq), q2 = xml.find('"', q1 + 1);
        std::string key = xml.substr(i, eq - i);
        key.erase(0, key.find_first_not_of(" \n"));
        out[key] = xml.substr(q1 + 1, q2 - q1 - 1);
        i = q2 + 1;
    }
    return out;
}

struct Array {
    std::string section;  // PointData, CellData, Points, Cells
    std::map<std::string, std::string> attr;
    std::vector<double> values;
};

// Every DataArray with its section and numbers.
std::vector<Array> arrays(const std::string& xml) {
    std::vector<Array> out;
    for (std::size_t at = xml.find("<DataArray"); at != std::string::npos; at = xml.find("<DataArray", at + 1)) {
        Array a;
        for (const char* s : {"PointData", "CellData", "Points", "Cells"}) {
            const std::size_t open = xml.rfind(std::string("<") + s + ">", at);
            const std::size_t closed = xml.rfind(std::string("</") + s + ">", at);
            if (open != std::string::npos && (closed == std::string::npos || closed < open)) a.section = s;
        }
        a.attr = attributes(xml, at);
        const std::size_t body = xml.find('>', at) + 1, end = xml.find("</DataArray>", body);
        std::istringstream in(xml.substr(body, end - body));
        std::string token;
        while (in >> token) {
            double v = 0;
            const auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
            EXPECT_TRUE(ec == std::errc() && p == token.data() + token.size()) << token;
            a.values.push_back(v);
        }
        out.push_back(std::move(a));
    }
    return out;
}

const Array& named(const std::vector<Array>& all, const std::string& name) {
    for (const auto& a : all)
        if (a.attr.count("Name") && a.attr.at("Name") == name) return a;
    throw std::runtime_error("no DataArray " + name);
}

struct Frame {
    Mesh mesh = structured_block({0, 0.01, 0.02}, {0, 0.01}, {0, 0.005}, {0});  // 2 cells, 12 points
    std::vector<double> ux, uy, uz, vx, vy, vz, temperature;
    std::vector<double> sxx, syy, szz, sxy, syz, szx, eps_p, energy, hourglass;
    Frame() {
        const std::size_t n = mesh.num_nodes(), m = mesh.num_elements();
        for (std::size_t i = 0; i < n; ++i) {
            ux.push_back(1e-4 * static_cast<double>(i));
            uy.push_back(-2e-5 * static_cast<double>(i));
            uz.push_back(1.0 / 3.0 * static_cast<double>(i));
            vx.push_back(0.1);
            vy.push_back(-0.2);
            vz.push_back(-5.5 + static_cast<double>(i));
            temperature.push_back(293.15);
        }
        for (std::size_t e = 0; e < m; ++e) {
            const double s = static_cast<double>(e + 1);
            sxx.push_back(1e5 * s), syy.push_back(2e5 * s), szz.push_back(3e5 * s);
            sxy.push_back(4e5 * s), syz.push_back(5e5 * s), szx.push_back(6e5 * s);
            eps_p.push_back(0.01 * s);
            energy.push_back(0.125 * s);
        }
        for (std::size_t k = 0; k < 12 * m; ++k) hourglass.push_back(static_cast<double>(k) - 7.0);
    }
    VtuPiece piece() const {
        VtuPiece p{mesh.x, mesh.y, mesh.z, mesh.connectivity, {}, {}};
        p.point_data = {VtuField::vector("displacement", ux, uy, uz), VtuField::vector("velocity", vx, vy, vz),
                        VtuField::scalar("temperature", temperature)};
        p.cell_data = {VtuField::tensor("stress", sxx, syy, szz, sxy, syz, szx),
                       VtuField::scalar("plastic_strain", eps_p), VtuField::scalar("internal_energy", energy),
                       VtuField::interleaved("hourglass_force", 12, hourglass)};
        return p;
    }
};

TEST(Vtu, TheFileHasVtksUnstructuredGridLayout) {
    const fs::path dir = fresh_dir("layout");
    const Frame f;
    write_vtu(dir / "frame.vtu", f.piece());
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << "a temporary file was left";
    const std::string xml = slurp(dir / "frame.vtu");
    ASSERT_TRUE(xml.starts_with("<?xml version=\"1.0\"?>\n<VTKFile"));
    const auto file = attributes(xml, xml.find("<VTKFile"));
    EXPECT_EQ(file.at("type"), "UnstructuredGrid");
    EXPECT_EQ(file.at("byte_order"), "LittleEndian");
    const auto piece = attributes(xml, xml.find("<Piece"));
    EXPECT_EQ(piece.at("NumberOfPoints"), "12");
    EXPECT_EQ(piece.at("NumberOfCells"), "2");
    for (const std::string tag : {"VTKFile", "UnstructuredGrid", "Piece", "PointData", "CellData", "Points", "Cells"}) {
        EXPECT_EQ(count(xml, "<" + tag + ">") + count(xml, "<" + tag + " "), 1) << tag;  // opened once
        EXPECT_EQ(count(xml, "</" + tag + ">"), 1) << tag;                                 // closed once
    }
    EXPECT_EQ(count(xml, "<DataArray "), count(xml, "</DataArray>"));
    const auto all = arrays(xml);
    ASSERT_EQ(all.size(), 3u + 4u + 1u + 3u);

    const std::size_t n = 12, m = 2;
    const auto& u = named(all, "displacement");
    EXPECT_EQ(u.section, "PointData");
    EXPECT_EQ(u.attr.at("NumberOfComponents"), "3");
    EXPECT_EQ(u.attr.at("type"), "Float64");
    EXPECT_EQ(u.attr.at("format"), "ascii");
    ASSERT_EQ(u.values.size(), 3 * n);
    for (std::size_t i = 0; i < n; ++i) {  // exact: the shortest round-trip text
        EXPECT_EQ(u.values[3 * i], f.ux[i]);
        EXPECT_EQ(u.values[3 * i + 1], f.uy[i]);
        EXPECT_EQ(u.values[3 * i + 2], f.uz[i]);
    }
    EXPECT_EQ(named(all, "velocity").values[3 * 11 + 2], 5.5);
    EXPECT_EQ(named(all, "temperature").attr.at("NumberOfComponents"), "1");
    EXPECT_EQ(named(all, "temperature").values, f.temperature);

    const auto& s = named(all, "stress");
    EXPECT_EQ(s.section, "CellData");
    EXPECT_EQ(s.attr.at("NumberOfComponents"), "9");
    ASSERT_EQ(s.values.size(), 9 * m);
    for (std::size_t e = 0; e < m; ++e) {  // row-major XX XY XZ / YX YY YZ / ZX ZY ZZ
        const double* t = &s.values[9 * e];
        const double expect[9] = {f.sxx[e], f.sxy[e], f.szx[e], f.sxy[e], f.syy[e], f.syz[e], f.szx[e], f.syz[e], f.szz[e]};
        for (int k = 0; k < 9; ++k) EXPECT_EQ(t[k], expect[k]) << "cell " << e << " component " << k;
    }
    EXPECT_EQ(named(all, "plastic_strain").values, f.eps_p);
    EXPECT_EQ(named(all, "internal_energy").values, f.energy);
    EXPECT_EQ(named(all, "hourglass_force").attr.at("NumberOfComponents"), "12");
    EXPECT_EQ(named(all, "hourglass_force").values, f.hourglass);

    const auto& points = named(all, "Points");
    EXPECT_EQ(points.section, "Points");
    ASSERT_EQ(points.values.size(), 3 * n);
    for (std::size_t i = 0; i < n; ++i) {
        EXPECT_EQ(points.values[3 * i], f.mesh.x[i]);
        EXPECT_EQ(points.values[3 * i + 1], f.mesh.y[i]);
        EXPECT_EQ(points.values[3 * i + 2], f.mesh.z[i]);
    }
    const auto& conn = named(all, "connectivity");
    EXPECT_EQ(conn.section, "Cells");
    EXPECT_EQ(conn.attr.at("type"), "Int32");
    ASSERT_EQ(conn.values.size(), 8 * m);
    for (std::size_t k = 0; k < 8 * m; ++k) EXPECT_EQ(conn.values[k], f.mesh.connectivity[k]);
    EXPECT_EQ(named(all, "offsets").values, (std::vector<double>{8, 16}));
    EXPECT_EQ(named(all, "types").attr.at("type"), "UInt8");
    EXPECT_EQ(named(all, "types").values, (std::vector<double>{12, 12}));  // VTK_HEXAHEDRON
}

TEST(Vtu, ASeriesWritesFramesAndACollectionThatListsThem) {
    const fs::path dir = fresh_dir("series");
    const Frame f;
    VtuSeries series(dir / "out", "impact");
    const double times[] = {0.0, 1e-4, 2.5e-4};
    for (double t : times) series.write(t, f.piece());
    EXPECT_EQ(series.pvd(), dir / "out" / "impact.pvd");
    const std::string xml = slurp(series.pvd());
    EXPECT_EQ(attributes(xml, xml.find("<VTKFile")).at("type"), "Collection");
    std::vector<std::map<std::string, std::string>> sets;
    for (std::size_t at = xml.find("<DataSet"); at != std::string::npos; at = xml.find("<DataSet", at + 1))
        sets.push_back(attributes(xml, at));
    ASSERT_EQ(sets.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(std::stod(sets[i].at("timestep")), times[i]);
        EXPECT_EQ(sets[i].at("file"), "impact_00000" + std::to_string(i) + ".vtu");  // relative
        EXPECT_TRUE(fs::exists(dir / "out" / sets[i].at("file")));
    }
    EXPECT_NE(error_of([&] { series.write(2.5e-4, f.piece()); }).find("is not after the previous"), std::string::npos);
    // An absolute path in a collection is written relative to the .pvd's directory.
    const PvdEntry entries[] = {{0.0, dir / "out" / "impact_000000.vtu"}, {1.0, "sub/b.vtu"}};
    write_pvd(dir / "out" / "two.pvd", entries);
    const std::string two = slurp(dir / "out" / "two.pvd");
    EXPECT_NE(two.find("file=\"impact_000000.vtu\""), std::string::npos) << two;
    EXPECT_NE(two.find("file=\"sub/b.vtu\""), std::string::npos) << two;
}

TEST(Vtu, BadArraysAndUnwritableFilesAreRefusedByName) {
    const fs::path dir = fresh_dir("errors");
    const Frame f;
    VtuPiece p = f.piece();
    std::vector<double> short_values(5, 0.0);
    p.point_data.push_back(VtuField::scalar("pressure", short_values));
    std::string e = error_of([&] { write_vtu(dir / "a.vtu", p); });
    EXPECT_NE(e.find("point field \"pressure\" has 5 values where 12 are expected"), std::string::npos) << e;

    p = f.piece();
    std::vector<double> bad = f.eps_p;
    bad[1] = NAN;
    p.cell_data.push_back(VtuField::scalar("damage", bad));
    e = error_of([&] { write_vtu(dir / "a.vtu", p); });
    EXPECT_NE(e.find("cell field \"damage\": value 1 is not finite"), std::string::npos) << e;

    p = f.piece();
    p.cell_data.push_back(VtuField::scalar("a<b", f.eps_p));
    EXPECT_NE(error_of([&] { write_vtu(dir / "a.vtu", p); }).find("field name \"a<b\""), std::string::npos);

    p = f.piece();
    std::vector<std::int32_t> conn(f.mesh.connectivity);
    conn[3] = 12;
    p.connectivity = conn;
    EXPECT_NE(error_of([&] { write_vtu(dir / "a.vtu", p); }).find("cell 0 names point 12 of 12"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "a.vtu"));

    std::ofstream(dir / "blocker") << "a file where a directory should be";
    e = error_of([&] { write_vtu(dir / "blocker" / "b.vtu", f.piece()); });
    EXPECT_NE(e.find((dir / "blocker" / "b.vtu").string()), std::string::npos) << e;
}

TEST(Vtu, VtksOwnReaderOpensTheFile) {
    if (std::system("python3 -c 'import vtk' > /dev/null 2>&1") != 0)
        GTEST_SKIP() << "python3 with the vtk module is not installed; the XML layout test above stands";
    const fs::path dir = fresh_dir("vtk");
    write_vtu(dir / "frame.vtu", Frame().piece());
    std::ofstream(dir / "check.py")
        << "import sys, vtk\n"
           "r = vtk.vtkXMLUnstructuredGridReader()\nr.SetFileName(sys.argv[1])\nr.Update()\n"
           "g = r.GetOutput()\n"
           "print(g.GetNumberOfPoints(), g.GetNumberOfCells(), g.GetCellType(0),\n"
           "      g.GetPointData().GetArray('displacement').GetNumberOfComponents(),\n"
           "      g.GetCellData().GetArray('stress').GetNumberOfComponents(),\n"
           "      g.GetCellData().GetArray('plastic_strain').GetValue(1))\n";
    const std::string command = "python3 " + (dir / "check.py").string() + " " + (dir / "frame.vtu").string() +
                                " > " + (dir / "out.txt").string();
    ASSERT_EQ(std::system(command.c_str()), 0);
    EXPECT_EQ(slurp(dir / "out.txt"), "12 2 12 3 9 0.02\n");
}

}  // namespace
}  // namespace crushpad::fe::mesh_io
