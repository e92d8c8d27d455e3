#include "fe_head/mesh_io/vtu_writer.hpp"

#include <unistd.h>

#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/error.hpp"

namespace crushpad::fe::mesh_io {
namespace {
namespace fs = std::filesystem;

// Shortest text that reads back to the same double.
void put(std::ostream& out, double v) {
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    out.write(buf, end - buf);
}

void check_name(const fs::path& file, const std::string& name) {
    if (name.empty() || name.find_first_of("\"<>&\n") != std::string::npos) {
        throw Error("writing " + file.string() + ": the field name \"" + name +
                    "\" must be non-empty and free of '\"', '<', '>', '&' and newlines");
    }
}

// Checks the field against n tuples: layout, lengths, finite values.
void check_field(const fs::path& file, const VtuField& f, std::size_t n, const char* where) {
    check_name(file, f.name);
    const std::string what = "writing " + file.string() + ": " + where + " field \"" + f.name + "\"";
    if (f.components < 1 || f.components > 64)
        throw Error(what + " has " + std::to_string(f.components) + " components (1..64)");
    const auto c = static_cast<std::size_t>(f.components);
    if (f.symmetric_tensor && (f.components != 6 || f.arrays.size() != 6))
        throw Error(what + ": a symmetric tensor is 6 arrays xx yy zz xy yz zx");
    const bool interleaved = f.arrays.size() == 1 && c > 1;
    if (!interleaved && f.arrays.size() != c) {
        throw Error(what + " has " + std::to_string(f.arrays.size()) + " arrays for " +
                    std::to_string(c) + " components (one per component, or one interleaved)");
    }
    for (const auto& a : f.arrays) {
        const std::size_t expected = interleaved ? n * c : n;
        if (a.size() != expected) {
            throw Error(what + " has " + std::to_string(a.size()) + " values where " +
                        std::to_string(expected) + " are expected (" + std::to_string(n) + " " +
                        where + "s x " + std::to_string(c) + " components)");
        }
        for (std::size_t i = 0; i < a.size(); ++i) {
            if (!std::isfinite(a[i])) {
                throw Error(what + ": value " + std::to_string(i) + " is not finite (" + std::to_string(a[i]) +
                            "); VTK's ASCII format cannot hold it");
            }
        }
    }
}

double value(const VtuField& f, std::size_t i, std::size_t c) {
    const auto n = static_cast<std::size_t>(f.components);
    return f.arrays.size() == 1 && n > 1 ? f.arrays[0][i * n + c] : f.arrays[c][i];
}

void write_field(std::ostream& out, const VtuField& f, std::size_t n) {
    // Voigt xx yy zz xy yz zx -> row-major 3x3.
    static constexpr int full[9] = {0, 3, 5, 3, 1, 4, 5, 4, 2};
    const int written = f.symmetric_tensor ? 9 : f.components;
    out << "        <DataArray type=\"Float64\" Name=\"" << f.name << "\" NumberOfComponents=\""
        << written << "\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) {
        out << "          ";
        for (int c = 0; c < written; ++c) {
            if (c) out << ' ';
            put(out, value(f, i, static_cast<std::size_t>(f.symmetric_tensor ? full[c] : c)));
        }
        out << '\n';
    }
    out << "        </DataArray>\n";
}

// Writes through `body` into a temporary file beside `file`, then renames it into place.
template <class Body>
void write_file(const fs::path& file, Body&& body) {
    if (file.has_parent_path()) {
        std::error_code ec;
        fs::create_directories(file.parent_path(), ec);
        if (ec) throw Error("cannot create the directory of " + file.string() + ": " + ec.message());
    }
    static std::atomic<unsigned> counter{0};  // unique per process and call
    fs::path temp = file;
    temp += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    try {
        std::ofstream out(temp, std::ios::binary);
        if (!out) throw Error("cannot write " + file.string() + " (cannot create " + temp.string() + ")");
        body(out);
        out.flush();
        if (!out) throw Error("error while writing " + file.string() + " (disk full?)");
        out.close();
        if (out.fail()) throw Error("error while closing " + file.string() + " (disk full?)");
        std::error_code ec;
        fs::rename(temp, file, ec);
        if (ec) throw Error("cannot rename " + temp.string() + " to " + file.string() + ": " + ec.message());
    } catch (...) {
        std::error_code ignored;
        fs::remove(temp, ignored);
        throw;
    }
}

std::string xml_escape(const std::string& s) {
    std::string out;
    for (const char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

}  // namespace

VtuField VtuField::scalar(std::string name, std::span<const double> values) {
    return {std::move(name), 1, {values}, false};
}

VtuField VtuField::vector(std::string name, std::span<const double> x, std::span<const double> y,
                          std::span<const double> z) {
    return {std::move(name), 3, {x, y, z}, false};
}

VtuField VtuField::tensor(std::string name, std::span<const double> xx, std::span<const double> yy,
                          std::span<const double> zz, std::span<const double> xy,
                          std::span<const double> yz, std::span<const double> zx) {
    return {std::move(name), 6, {xx, yy, zz, xy, yz, zx}, true};
}

VtuField VtuField::interleaved(std::string name, int components, std::span<const double> values) {
    return {std::move(name), components, {values}, false};
}

void write_vtu(const fs::path& file, const VtuPiece& piece) {
    const std::size_t n = piece.x.size();
    if (piece.y.size() != n || piece.z.size() != n) {
        throw Error("writing " + file.string() + ": x, y and z have " + std::to_string(n) + ", " +
                    std::to_string(piece.y.size()) + " and " + std::to_string(piece.z.size()) + " points");
    }
    if (piece.connectivity.size() % 8 != 0) {
        throw Error("writing " + file.string() + ": the connectivity has " +
                    std::to_string(piece.connectivity.size()) + " entries, not 8 per hexahedron");
    }
    const std::size_t cells = piece.connectivity.size() / 8;
    for (std::size_t i = 0; i < piece.connectivity.size(); ++i) {
        const std::int32_t p = piece.connectivity[i];
        if (p < 0 || static_cast<std::size_t>(p) >= n) {
            throw Error("writing " + file.string() + ": cell " + std::to_string(i / 8) + " names point " +
                        std::to_string(p) + " of " + std::to_string(n));
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(piece.x[i]) || !std::isfinite(piece.y[i]) || !std::isfinite(piece.z[i]))
            throw Error("writing " + file.string() + ": point " + std::to_string(i) + " has a non-finite coordinate");
    }
    for (const auto& f : piece.point_data) check_field(file, f, n, "point");
    for (const auto& f : piece.cell_data) check_field(file, f, cells, "cell");

    write_file(file, [&](std::ostream& out) {
        out << "<?xml version=\"1.0\"?>\n"
               "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
               "  <UnstructuredGrid>\n"
            << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << cells << "\">\n";
        out << "      <PointData>\n";
        for (const auto& f : piece.point_data) write_field(out, f, n);
        out << "      </PointData>\n      <CellData>\n";
        for (const auto& f : piece.cell_data) write_field(out, f, cells);
        out << "      </CellData>\n      <Points>\n"
               "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">\n";
        for (std::size_t i = 0; i < n; ++i) {
            out << "          ";
            put(out, piece.x[i]);
            out << ' ';
            put(out, piece.y[i]);
            out << ' ';
            put(out, piece.z[i]);
            out << '\n';
        }
        out << "        </DataArray>\n      </Points>\n      <Cells>\n"
               "        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
        for (std::size_t e = 0; e < cells; ++e) {
            out << "         ";
            for (std::size_t k = 0; k < 8; ++k) out << ' ' << piece.connectivity[8 * e + k];
            out << '\n';
        }
        out << "        </DataArray>\n"
               "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
        for (std::size_t e = 0; e < cells; ++e) out << "          " << 8 * (e + 1) << '\n';
        out << "        </DataArray>\n"
               "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
        for (std::size_t e = 0; e < cells; ++e) out << "          12\n";
        out << "        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
    });
}

void write_pvd(const fs::path& file, std::span<const PvdEntry> entries) {
    const fs::path dir = file.parent_path();
    for (std::size_t i = 0; i < entries.size(); ++i) {
        if (!std::isfinite(entries[i].time) || (i > 0 && entries[i].time < entries[i - 1].time)) {
            throw Error("writing " + file.string() + ": the time of frame " + std::to_string(i) + " (" +
                        std::to_string(entries[i].time) + " s) must be finite and not before the previous one");
        }
    }
    write_file(file, [&](std::ostream& out) {
        out << "<?xml version=\"1.0\"?>\n"
               "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
               "  <Collection>\n";
        for (const auto& e : entries) {
            fs::path shown = e.file;
            if (e.file.is_absolute()) {
                shown = e.file.lexically_relative(fs::absolute(dir.empty() ? fs::path(".") : dir));
                if (shown.empty()) shown = e.file;  // no relative path (another root): keep it absolute
            }
            out << "    <DataSet timestep=\"";
            put(out, e.time);
            out << "\" group=\"\" part=\"0\" file=\"" << xml_escape(shown.generic_string()) << "\"/>\n";
        }
        out << "  </Collection>\n</VTKFile>\n";
    });
}

VtuSeries::VtuSeries(fs::path directory, std::string base)
    : directory_(std::move(directory)), base_(std::move(base)) {
    if (base_.empty() || base_.find_first_of("/\\\"<>&") != std::string::npos)
        throw Error("VtuSeries: the base name \"" + base_ + "\" must be a plain file name");
    pvd_ = directory_ / (base_ + ".pvd");
}

fs::path VtuSeries::write(double time, const VtuPiece& piece) {
    if (!entries_.empty() && !(time > entries_.back().time)) {
        throw Error("writing " + pvd_.string() + ": frame time " + std::to_string(time) +
                    " s is not after the previous frame's " + std::to_string(entries_.back().time) + " s");
    }
    char index[16];
    std::snprintf(index, sizeof index, "%06zu", entries_.size());
    const std::string name = base_ + "_" + index + ".vtu";
    const fs::path file = directory_ / name;
    write_vtu(file, piece);
    entries_.push_back({time, name});
    write_pvd(pvd_, entries_);
    return file;
}

}  // namespace crushpad::fe::mesh_io
