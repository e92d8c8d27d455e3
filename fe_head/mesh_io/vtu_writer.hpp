#pragma once
// ParaView output: VTK XML UnstructuredGrid files (.vtu, ASCII) of a hex mesh with point and cell
// fields, and the .pvd collection that makes a time series of them. The writer takes plain arrays
// (spans over the solver's struct-of-arrays: one array per component, or one interleaved array),
// so nothing is copied to write a frame. Cells are VTK_HEXAHEDRON (12), whose node order is
// hex8.hpp's. Files are written to a temporary name beside the target and renamed when complete,
// so a reader never sees half a file; every stream error is an Error naming the file.
//
// Open the .pvd in ParaView; "Warp By Vector" with the displacement shows the deformed shape when
// the points are the reference coordinates.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace crushpad::fe::mesh_io {

/// A named field with one tuple per point or per cell.
struct VtuField {
    std::string name;  ///< non-empty, free of '"', '<', '>' and '&'
    int components = 1;
    /// Either one array per component (each n long) or one interleaved array (n * components).
    std::vector<std::span<const double>> arrays;
    /// 6 arrays xx yy zz xy yz zx (crushpad's Voigt order) written as a full 9-component tensor,
    /// which ParaView shows as a tensor (components XX XY XZ YX ... ZZ).
    bool symmetric_tensor = false;

    static VtuField scalar(std::string name, std::span<const double> values);
    static VtuField vector(std::string name, std::span<const double> x, std::span<const double> y,
                           std::span<const double> z);
    static VtuField tensor(std::string name, std::span<const double> xx, std::span<const double> yy,
                           std::span<const double> zz, std::span<const double> xy,
                           std::span<const double> yz, std::span<const double> zx);
    static VtuField interleaved(std::string name, int components, std::span<const double> values);
};

/// One frame: the points, the hexahedra and their fields.
struct VtuPiece {
    std::span<const double> x, y, z;             ///< point coordinates (m)
    std::span<const std::int32_t> connectivity;  ///< 8 point indices per cell, hex8 order
    std::vector<VtuField> point_data;            ///< e.g. displacement, velocity
    std::vector<VtuField> cell_data;             ///< e.g. stress, plastic_strain, internal_energy
};

/// Writes `file` (.vtu). Throws Error when the arrays disagree in length, a node index is out of
/// range, a value is not finite (VTK's ASCII reader cannot read nan or inf), a name is not
/// XML-safe, or the file cannot be written.
void write_vtu(const std::filesystem::path& file, const VtuPiece& piece);

struct PvdEntry {
    double time;                 ///< s
    std::filesystem::path file;  ///< the .vtu, relative to the .pvd's directory or absolute
};

/// Writes a ParaView collection (.pvd) listing the frames with their times (finite, ascending);
/// each file is written relative to the .pvd's directory, so the directory can be moved whole.
void write_pvd(const std::filesystem::path& file, std::span<const PvdEntry> entries);

/// A time series written as it runs: write() puts frame n in <dir>/<base>_<n, 6 digits>.vtu and
/// rewrites <dir>/<base>.pvd, so the collection is complete after every frame, even if the run
/// stops later.
class VtuSeries {
public:
    VtuSeries(std::filesystem::path directory, std::string base);
    /// Writes one frame at `time` (after the previous one); returns the .vtu's path.
    std::filesystem::path write(double time, const VtuPiece& piece);
    const std::filesystem::path& pvd() const { return pvd_; }
    const std::vector<PvdEntry>& entries() const { return entries_; }

private:
    std::filesystem::path directory_, pvd_;
    std::string base_;
    std::vector<PvdEntry> entries_;
};

}  // namespace crushpad::fe::mesh_io
