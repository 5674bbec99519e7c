#include "dem/records/vtu_writer.h"

#include <fmt/format.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace tribo::records {

namespace {
static_assert(std::endian::native == std::endian::little, "the .vtu files are written little-endian as stored");

// One appended block: its byte count (UInt64), then the values as stored in memory.
struct Appended {
    std::string bytes;
    template <class T>
    std::size_t add(const std::vector<T>& v) {
        const std::size_t offset = bytes.size();
        const std::uint64_t n = v.size() * sizeof(T);
        bytes.append(reinterpret_cast<const char*>(&n), sizeof n);
        bytes.append(reinterpret_cast<const char*>(v.data()), n);
        return offset;
    }
};

void write_atomically(const std::string& path, const std::string& content) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary);
        if (!out) throw std::runtime_error("cannot write " + path);
        out.write(content.data(), static_cast<std::streamsize>(content.size()));
        if (!out) throw std::runtime_error("write failed for " + path);
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw std::runtime_error("cannot rename into place: " + path);
}

std::vector<double> flat(const std::vector<Eigen::Vector3d>& v) {
    std::vector<double> out;
    out.reserve(3 * v.size());
    for (const auto& x : v) out.insert(out.end(), {x.x(), x.y(), x.z()});
    return out;
}

std::vector<std::int32_t> ints(const std::vector<int>& v) { return {v.begin(), v.end()}; }
}  // namespace

void write_vtu(const std::string& path, const ParticleSnapshot& s) {
    const std::size_t n = s.position.size();
    Appended a;
    std::string point_data;
    const auto array = [&](const char* type, const std::string& name, int components, std::size_t offset) {
        point_data += fmt::format("        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" "
                                  "offset=\"{}\"/>\n",
                                  type, name, components, offset);
    };
    array("Float64", "radius_m", 1, a.add(s.radius));
    array("Int32", "species", 1, a.add(ints(s.species)));
    array("Int32", "id", 1, a.add(ints(s.id)));
    array("Float64", "velocity_m_s", 3, a.add(flat(s.velocity)));
    for (std::size_t c = 0; c < s.channels.size(); ++c) array("Float64", "charge_" + s.channels[c] + "_C", 1, a.add(s.charge[c]));
    array("Int32", "n_pw_contacts", 1, a.add(ints(s.n_pw_contacts)));
    array("Int32", "n_pp_contacts", 1, a.add(ints(s.n_pp_contacts)));
    const std::size_t points = a.add(flat(s.position));
    std::vector<std::int64_t> connectivity(n), offsets(n);
    for (std::size_t k = 0; k < n; ++k) connectivity[k] = static_cast<std::int64_t>(k), offsets[k] = static_cast<std::int64_t>(k + 1);
    const std::size_t conn = a.add(connectivity), offs = a.add(offsets);
    const std::size_t types = a.add(std::vector<std::uint8_t>(n, 1));  // VTK_VERTEX
    std::string xml = fmt::format(
        "<?xml version=\"1.0\"?>\n"
        "<!-- tribo particles, t = {:.9e} s; SI units -->\n"
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        "  <UnstructuredGrid>\n"
        "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n"
        "      <PointData Scalars=\"radius_m\" Vectors=\"velocity_m_s\">\n{}      </PointData>\n"
        "      <Points>\n"
        "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\"{}\"/>\n"
        "      </Points>\n"
        "      <Cells>\n"
        "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"{}\"/>\n"
        "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"{}\"/>\n"
        "        <DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"{}\"/>\n"
        "      </Cells>\n"
        "    </Piece>\n"
        "  </UnstructuredGrid>\n"
        "  <AppendedData encoding=\"raw\">\n_",
        s.t_s, n, n, point_data, points, conn, offs, types);
    xml += a.bytes;
    xml += "\n  </AppendedData>\n</VTKFile>\n";
    write_atomically(path, xml);
}

void PvdSeries::write(const std::string& path) const {
    std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
                    "  <Collection>\n";
    for (const auto& [file, t] : entries_)
        s += fmt::format("    <DataSet timestep=\"{:.9e}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t, file);
    s += "  </Collection>\n</VTKFile>\n";
    write_atomically(path, s);
}

}  // namespace tribo::records
