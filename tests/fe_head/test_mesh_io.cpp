// The mesh readers on one 2 x 2 x 2 block written in both formats (meshes/make_block.py): the
// .inp and the .msh give the same nodes, elements, sets and outward-oriented surfaces, and the
// mesh is fe::structured_block's once the file's ids are mapped back.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "core/error.hpp"
#include "fe_head/hex8.hpp"
#include "fe_head/mesh.hpp"
#include "fe_head/mesh_io/abaqus_inp.hpp"
#include "fe_head/mesh_io/gmsh_msh.hpp"
#include "fe_head/mesh_io/hex_check.hpp"
#include "fe_head/mesh_io/imported_mesh.hpp"

namespace crushpad::fe::mesh_io {
namespace {

namespace fs = std::filesystem;

const fs::path meshes = fs::path(CRUSHPAD_SOURCE_DIR) / "tests/fe_head/meshes";

std::string error_of(auto&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

fs::path write_temp(const std::string& name, const std::string& text) {
    const fs::path dir = fs::temp_directory_path() / "crushpad_test_mesh_io";
    fs::create_directories(dir);
    const fs::path file = dir / name;
    std::ofstream(file) << text;
    return file;
}

std::set<std::int64_t> node_ids(const ImportedMesh& m, const std::vector<std::int32_t>& nodes) {
    std::set<std::int64_t> ids;
    for (auto n : nodes) ids.insert(m.node_ids[static_cast<std::size_t>(n)]);
    return ids;
}

std::set<std::int64_t> element_ids(const ImportedMesh& m, const std::vector<std::int32_t>& elements) {
    std::set<std::int64_t> ids;
    for (auto e : elements) ids.insert(m.element_ids[static_cast<std::size_t>(e)]);
    return ids;
}

// Faces of a surface as the file's node ids, in their (oriented) order.
std::set<std::array<std::int64_t, 4>> face_ids(const ImportedMesh& m, const Surface& s) {
    std::set<std::array<std::int64_t, 4>> faces;
    for (const Face& f : s.faces) {
        std::array<std::int64_t, 4> ids;
        for (int i = 0; i < 4; ++i) ids[i] = m.node_ids[static_cast<std::size_t>(f[i])];
        // The same cycle may start at any corner: start at the smallest id.
        std::rotate(ids.begin(), std::min_element(ids.begin(), ids.end()), ids.end());
        faces.insert(ids);
    }
    return faces;
}

// Unit normal of a face by the right-hand rule (cross product of the diagonals).
std::array<double, 3> normal(const Mesh& mesh, const Face& f) {
    auto p = [&](int i) {
        const auto n = static_cast<std::size_t>(f[i]);
        return std::array<double, 3>{mesh.x[n], mesh.y[n], mesh.z[n]};
    };
    const auto a = p(0), b = p(1), c = p(2), d = p(3);
    const double d1[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double d2[3] = {d[0] - b[0], d[1] - b[1], d[2] - b[2]};
    std::array<double, 3> n = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                               d1[0] * d2[1] - d1[1] * d2[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (auto& v : n) v /= len;
    return n;
}

void expect_surface(const ImportedMesh& m, const std::string& name, std::array<double, 3> outward,
                    int axis, double at) {
    SCOPED_TRACE("surface " + name);
    const Surface& s = m.surface(name);
    ASSERT_EQ(s.faces.size(), 4u);
    ASSERT_EQ(s.face_element.size(), 4u);
    EXPECT_EQ(s.nodes.size(), 9u);
    for (std::size_t i = 0; i < s.faces.size(); ++i) {
        const auto n = normal(m.mesh, s.faces[i]);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(n[k], outward[k], 1e-12);
        const auto e = static_cast<std::size_t>(s.face_element[i]);
        for (const auto node : s.faces[i]) {
            const auto nn = static_cast<std::size_t>(node);
            const double c[3] = {m.mesh.x[nn], m.mesh.y[nn], m.mesh.z[nn]};
            EXPECT_NEAR(c[axis], at, 1e-15);
            const auto* conn = &m.mesh.connectivity[8 * e];
            EXPECT_NE(std::find(conn, conn + 8, node), conn + 8) << "a face node not of its element";
        }
    }
}

// The checks both formats must pass: the block of make_block.py, read in metres.
void expect_block(const ImportedMesh& m) {
    ASSERT_EQ(m.mesh.num_nodes(), 27u);
    ASSERT_EQ(m.mesh.num_elements(), 8u);
    ASSERT_EQ(m.mesh.connectivity.size(), 64u);
    ASSERT_EQ(m.node_ids.size(), 27u);
    ASSERT_EQ(m.element_ids.size(), 8u);
    ASSERT_EQ(m.element_type.size(), 8u);
    EXPECT_TRUE(std::all_of(m.mesh.element_material.begin(), m.mesh.element_material.end(),
                            [](auto v) { return v == 0; }));
    // Against structured_block: node id 100 + 3 index, element id 10 (index + 1).
    const Mesh ref = structured_block(graded_line(0, 0.02, 2, 1, true), graded_line(0, 0.03, 2, 1, true),
                                      graded_line(0, 0.01, 2, 1, true), {0, 0});
    std::vector<std::int32_t> to_ref(27);
    for (std::size_t d = 0; d < 27; ++d) {
        const std::int64_t id = m.node_ids[d];
        ASSERT_EQ((id - 100) % 3, 0) << id;
        const auto r = static_cast<std::size_t>((id - 100) / 3);
        ASSERT_LT(r, 27u);
        to_ref[d] = static_cast<std::int32_t>(r);
        EXPECT_NEAR(m.mesh.x[d], ref.x[r], 1e-15);
        EXPECT_NEAR(m.mesh.y[d], ref.y[r], 1e-15);
        EXPECT_NEAR(m.mesh.z[d], ref.z[r], 1e-15);
    }
    EXPECT_NE(to_ref[0], 0) << "the fixture lists the nodes shuffled; dense index = file order";
    for (std::size_t e = 0; e < 8; ++e) {
        const auto r = static_cast<std::size_t>(m.element_ids[e] / 10 - 1);
        ASSERT_LT(r, 8u);
        for (std::size_t k = 0; k < 8; ++k) {
            EXPECT_EQ(to_ref[static_cast<std::size_t>(m.mesh.connectivity[8 * e + k])], ref.connectivity[8 * r + k])
                << "element " << m.element_ids[e] << " corner " << k;
        }
    }
    EXPECT_EQ(element_ids(m, m.element_set("BOTTOM_LAYER")), (std::set<std::int64_t>{10, 20, 30, 40}));
    EXPECT_EQ(element_ids(m, m.element_set("TOP_LAYER")), (std::set<std::int64_t>{50, 60, 70, 80}));
    EXPECT_EQ(m.element_set("BLOCK").size(), 8u);
    for (const auto& [name, axis, at] : {std::tuple{"BOTTOM", 2, 0.0}, {"TOP", 2, 0.01}, {"XMAX", 0, 0.02}}) {
        const auto& set = m.node_set(name);
        EXPECT_EQ(set.size(), 9u) << name;
        EXPECT_TRUE(std::is_sorted(set.begin(), set.end()));
        for (auto n : set) {
            const auto nn = static_cast<std::size_t>(n);
            const double c[3] = {m.mesh.x[nn], m.mesh.y[nn], m.mesh.z[nn]};
            EXPECT_NEAR(c[axis], at, 1e-15) << name;
        }
    }
    expect_surface(m, "TOP", {0, 0, 1}, 2, 0.01);
    expect_surface(m, "BOTTOM", {0, 0, -1}, 2, 0.0);
    expect_surface(m, "XMAX", {1, 0, 0}, 0, 0.02);
}

TEST(MeshIo, ReadsTheAbaqusBlock) {
    const ImportedMesh m = read_abaqus_inp(meshes / "block.inp", {.length_scale = 1e-3});
    expect_block(m);
    EXPECT_EQ(m.element_type_names, (std::vector<std::string>{"C3D8R", "C3D8"}));
    for (std::size_t e = 0; e < 8; ++e)
        EXPECT_EQ(m.element_type_names[m.element_type[e]], m.element_ids[e] <= 40 ? "C3D8R" : "C3D8");
    EXPECT_EQ(m.node_set("ALL_NODES").size(), 27u);
    const Surface& nodes = m.surface("TOP_NODES");
    EXPECT_TRUE(nodes.faces.empty());
    EXPECT_EQ(nodes.nodes, m.node_set("TOP"));
    for (const char* k : {"*HEADING", "*MATERIAL", "*ELASTIC", "*DENSITY", "*SOLID SECTION", "*STEP", "*STATIC", "*END STEP"})
        EXPECT_NE(std::find(m.ignored_keywords.begin(), m.ignored_keywords.end(), k), m.ignored_keywords.end()) << k;
    EXPECT_EQ(std::find(m.ignored_keywords.begin(), m.ignored_keywords.end(), "*INCLUDE"), m.ignored_keywords.end());
    EXPECT_TRUE(m.warnings.empty());
}

TEST(MeshIo, ReadsTheGmshBlock) {
    const ImportedMesh m = read_gmsh_msh(meshes / "block.msh", {.length_scale = 1e-3});
    expect_block(m);
    EXPECT_EQ(m.element_type_names, (std::vector<std::string>{"hexahedron"}));
    EXPECT_EQ(m.ignored_keywords, (std::vector<std::string>{"$NodeData"}));
    // The y = 0 quadrangles are in no physical group: ignored, not a set.
    EXPECT_EQ(m.surfaces.size(), 3u);
    EXPECT_EQ(m.node_sets.size(), 3u);
    EXPECT_EQ(m.element_sets.size(), 3u);
    EXPECT_TRUE(m.warnings.empty());
}

TEST(MeshIo, BothFormatsGiveTheSameMeshSetsAndFaces) {
    const ImportedMesh a = read_mesh(meshes / "block.inp", {.length_scale = 1e-3});
    const ImportedMesh b = read_mesh(meshes / "block.msh", {.length_scale = 1e-3});
    ASSERT_EQ(a.mesh.num_nodes(), b.mesh.num_nodes());
    for (std::size_t i = 0; i < a.mesh.num_nodes(); ++i) {
        const auto j = static_cast<std::size_t>(b.node_index(a.node_ids[i]));
        EXPECT_EQ(a.mesh.x[i], b.mesh.x[j]);
        EXPECT_EQ(a.mesh.y[i], b.mesh.y[j]);
        EXPECT_EQ(a.mesh.z[i], b.mesh.z[j]);
    }
    for (std::size_t e = 0; e < a.mesh.num_elements(); ++e) {
        const auto f = static_cast<std::size_t>(b.element_index(a.element_ids[e]));
        for (std::size_t k = 0; k < 8; ++k) {
            EXPECT_EQ(a.node_ids[static_cast<std::size_t>(a.mesh.connectivity[8 * e + k])],
                      b.node_ids[static_cast<std::size_t>(b.mesh.connectivity[8 * f + k])]);
        }
    }
    for (const auto& [name, set] : b.element_sets) EXPECT_EQ(element_ids(a, a.element_set(name)), element_ids(b, set)) << name;
    for (const auto& [name, set] : b.node_sets) EXPECT_EQ(node_ids(a, a.node_set(name)), node_ids(b, set)) << name;
    for (const auto& [name, s] : b.surfaces) {
        EXPECT_EQ(face_ids(a, a.surface(name)), face_ids(b, s)) << name;
        EXPECT_EQ(node_ids(a, a.surface(name).nodes), node_ids(b, s.nodes)) << name;
    }
}

TEST(MeshIo, TheLengthScaleIsAppliedOnRead) {
    const ImportedMesh mm = read_mesh(meshes / "block.inp");  // default 1: the file's numbers
    EXPECT_EQ(*std::max_element(mm.mesh.x.begin(), mm.mesh.x.end()), 20.0);
    EXPECT_EQ(*std::max_element(mm.mesh.y.begin(), mm.mesh.y.end()), 30.0);
    const ImportedMesh m = read_mesh(meshes / "block.msh", {.length_scale = 0.001});
    EXPECT_DOUBLE_EQ(*std::max_element(m.mesh.z.begin(), m.mesh.z.end()), 0.01);
    for (double bad : {0.0, -1e-3, double(NAN), double(INFINITY)}) {
        const std::string e = error_of([&] { read_mesh(meshes / "block.inp", {.length_scale = bad}); });
        EXPECT_NE(e.find("length scale"), std::string::npos) << e;
    }
}

TEST(MeshIo, LookupsNameTheFileAndWhatItHas) {
    const ImportedMesh m = read_mesh(meshes / "block.inp", {.length_scale = 1e-3});
    const auto n = static_cast<std::size_t>(m.node_index(178));
    EXPECT_DOUBLE_EQ(m.mesh.x[n], 0.02);
    EXPECT_DOUBLE_EQ(m.mesh.y[n], 0.03);
    EXPECT_EQ(m.element_ids[static_cast<std::size_t>(m.element_index(60))], 60);
    std::string e = error_of([&] { m.node_index(101); });
    EXPECT_NE(e.find("block.inp defines no node 101"), std::string::npos) << e;
    e = error_of([&] { m.element_set("PADDING"); });
    EXPECT_NE(e.find("no element set \"PADDING\""), std::string::npos) << e;
    EXPECT_NE(e.find("\"BOTTOM_LAYER\""), std::string::npos) << e;
    e = error_of([&] { read_mesh("pad.stl"); });
    EXPECT_NE(e.find(".stl"), std::string::npos) << e;
    EXPECT_NE(e.find(".inp"), std::string::npos) << e;
    EXPECT_EQ(nodes_of_elements(m.mesh, m.element_set("TOP_LAYER")).size(), 18u);
}

TEST(MeshIo, WarnsOfUnusedNodesAndEmptySets) {
    const fs::path file = write_temp("unused.inp",
                                     "*NODE\n1,0,0,0\n2,1,0,0\n3,1,1,0\n4,0,1,0\n5,0,0,1\n6,1,0,1\n7,1,1,1\n"
                                     "8,0,1,1\n9, 5, 5, 5\n*ELEMENT,TYPE=C3D8\n1,1,2,3,4,5,6,7,8\n"
                                     "*NSET,NSET=NOTHING\n*NSET, NSET=REF\n9\n");
    const ImportedMesh m = read_mesh(file);
    ASSERT_EQ(m.warnings.size(), 2u);
    EXPECT_NE(m.warnings[0].find("1 of the 9 nodes belong to no element"), std::string::npos) << m.warnings[0];
    EXPECT_NE(m.warnings[1].find("unused.inp:13: node set \"NOTHING\" is empty"), std::string::npos) << m.warnings[1];
    EXPECT_EQ(m.node_set("REF"), (std::vector<std::int32_t>{8}));
}

TEST(MeshIo, IncludedDataLinesBelongToTheKeywordBeforeTheInclude) {
    // Abaqus includes text: a file of bare node lines after *NODE, as CalculiX decks often do.
    write_temp("bare_nodes.inp", "1,0,0,0\n2,1,0,0\n3,1,1,0\n4,0,1,0\n5,0,0,1\n6,1,0,1\n7,1,1,1\n8,0,1,1\n");
    const fs::path file = write_temp("with_bare_include.inp",
                                     "*NODE, NSET=N\n*INCLUDE, INPUT=bare_nodes.inp\n"
                                     "*ELEMENT, TYPE=C3D8R\n1,1,2,3,4,5,6,7,8\n");
    const ImportedMesh m = read_mesh(file);
    EXPECT_EQ(m.mesh.num_nodes(), 8u);
    EXPECT_EQ(m.node_set("N").size(), 8u);
    // An error in the included file names that file and its line.
    write_temp("bad_nodes.inp", "1,0,0,0\n2,1,0,zero\n");
    const fs::path bad = write_temp("with_bad_include.inp", "*NODE\n*INCLUDE, INPUT=bad_nodes.inp\n");
    const std::string e = error_of([&] { read_mesh(bad); });
    EXPECT_NE(e.find("bad_nodes.inp:2: z coordinate of node 2 \"zero\" is not a number"), std::string::npos) << e;
}

TEST(MeshIo, AKeywordLineMayContinueAfterATrailingComma) {
    const fs::path file = write_temp("continued_keyword.inp",
                                     "*NODE,\n   NSET = Corners\n1,0,0,0\n2,1,0,0\n3,1,1,0\n4,0,1,0\n"
                                     "5,0,0,1\n6,1,0,1\n7,1,1,1\n8,0,1,1\n*ELEMENT, TYPE=C3D8,\n ELSET=one\n"
                                     "1,1,2,3,4,5,6,7,8\n*ELSET, ELSET=TWO\n1\n");
    const ImportedMesh m = read_mesh(file);
    EXPECT_EQ(m.node_set("CORNERS").size(), 8u);
    EXPECT_EQ(m.element_set("ONE").size(), 1u);
    EXPECT_EQ(m.element_set("TWO").size(), 1u);
}

TEST(MeshIo, GmshSurfacesWithoutVolumesSayWhyThereAreNoElements) {
    // Gmsh saves only physical groups' elements when there are any: a surface group alone.
    const fs::path file = write_temp("surface_only.msh",
                                     "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n2 1 \"TOP\"\n"
                                     "$EndPhysicalNames\n$Entities\n0 0 1 0\n1 0 0 0 1 1 0 1 1 0\n$EndEntities\n"
                                     "$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n$EndNodes\n"
                                     "$Elements\n1 1 1 1\n2 1 3 1\n1 1 2 3 4\n$EndElements\n");
    const std::string e = error_of([&] { read_mesh(file); });
    EXPECT_NE(e.find("surface_only.msh: the file defines no 8-node hexahedra"), std::string::npos) << e;
    EXPECT_NE(e.find("Mesh.SaveAll = 1"), std::string::npos) << e;
}

std::string cube_with_node_8(const std::string& coordinates) {
    return "*NODE\n1,0,0,0\n2,1,0,0\n3,1,1,0\n4,0,1,0\n5,0,0,1\n6,1,0,1\n7,1,1,1\n8," + coordinates +
           "\n*ELEMENT,TYPE=C3D8\n1,1,2,3,4,5,6,7,8\n";
}

TEST(MeshIo, NumbersAsDecksWriteThem) {
    const ImportedMesh m = read_mesh(write_temp("numbers.inp", cube_with_node_8("+0.0D0, 1.0E+00, .1D1")));
    EXPECT_EQ(m.mesh.x[7], 0.0);
    EXPECT_EQ(m.mesh.y[7], 1.0);
    EXPECT_EQ(m.mesh.z[7], 1.0);
    for (const auto& [coordinates, words] :
         {std::pair{"0, 1, -Inf", "z coordinate of node 8 is \"-Inf\"; coordinates must be finite"},
          {"0, 1e999, 1", "y coordinate of node 8 \"1e999\" is out of the range of a double"},
          {"+-0, 1, 1", "x coordinate of node 8 \"+-0\" is not a number"},
          {"0, 1, 1 1", "z coordinate of node 8 \"1 1\" is not a number"}}) {
        const std::string e = error_of([&] { read_mesh(write_temp("bad_number.inp", cube_with_node_8(coordinates))); });
        EXPECT_NE(e.find("bad_number.inp:9: " + std::string(words)), std::string::npos) << e;
    }
}

TEST(HexCheck, ClassifiesCubesFoldsMirrorsAndFlats) {
    double x[8], y[8], z[8];
    for (int n = 0; n < 8; ++n) {
        x[n] = 0.5 * (1 + hex8::xi[n]) * 2.0;  // a 2 x 1 x 0.5 box: scaled Jacobian 1 everywhere
        y[n] = 0.5 * (1 + hex8::eta[n]);
        z[n] = 0.25 * (1 + hex8::zeta[n]);
    }
    HexShape s = check_hex(x, y, z);
    EXPECT_EQ(s.defect, HexDefect::None);
    EXPECT_NEAR(s.volume, 1.0, 1e-15);
    for (double j : s.scaled_jacobian) EXPECT_NEAR(j, 1.0, 1e-15);

    double xm[8], ym[8], zm[8];  // nodes 5-8 first: mirrored
    for (int n = 0; n < 8; ++n) {
        xm[n] = x[(n + 4) % 8];
        ym[n] = y[(n + 4) % 8];
        zm[n] = z[(n + 4) % 8];
    }
    s = check_hex(xm, ym, zm);
    EXPECT_EQ(s.defect, HexDefect::Mirrored);
    for (double j : s.scaled_jacobian) EXPECT_NEAR(j, -1.0, 1e-15);

    double xf[8], yf[8], zf[8];  // corner 7 (index 6) pulled through to near corner 1
    std::copy(x, x + 8, xf);
    std::copy(y, y + 8, yf);
    std::copy(z, z + 8, zf);
    xf[6] = 0.1, yf[6] = 0.1, zf[6] = 0.05;
    s = check_hex(xf, yf, zf);
    EXPECT_EQ(s.defect, HexDefect::Inverted);
    EXPECT_EQ(s.worst_corner, 6);
    EXPECT_GT(s.scaled_jacobian[0], 0.0);

    std::copy(z, z + 8, zf);  // a flat element: the top face on the bottom one
    for (int n = 4; n < 8; ++n) zf[n] = 0.0;
    EXPECT_EQ(check_hex(x, y, zf).defect, HexDefect::Degenerate);
    // A thin but valid element is not degenerate: the check is scaled, not absolute.
    for (int n = 4; n < 8; ++n) zf[n] = 1e-9;
    EXPECT_EQ(check_hex(x, y, zf).defect, HexDefect::None);
}

}  // namespace
}  // namespace crushpad::fe::mesh_io
