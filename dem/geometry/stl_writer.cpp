// ASCII STL writer with write-to-temporary-then-rename.
#include "dem/geometry/stl_writer.h"

#include "dem/geometry/tube_mesh.h"

#include <Eigen/Geometry>

#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace tribo::geometry {

namespace {

void append_number(std::string& out, double value) {
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    out.append(buffer.data(), result.ptr);
}

void append_vector(std::string& out, const char* keyword, const Eigen::Vector3d& v) {
    out += keyword;
    for (int i = 0; i < 3; ++i) {
        out += ' ';
        append_number(out, v[i]);
    }
    out += '\n';
}

// The whole file as text. Facet normal n = (b - a) x (c - a) / |.| (zero for a degenerate facet).
std::string stl_text(const TriangleMesh& mesh, std::string_view solid_name) {
    std::string out;
    out.reserve(64 + mesh.triangles.size() * 280);
    out += "solid ";
    out += solid_name;
    out += '\n';
    for (const auto& tri : mesh.triangles) {
        const Eigen::Vector3d& a = mesh.vertices.at(tri[0]);
        const Eigen::Vector3d& b = mesh.vertices.at(tri[1]);
        const Eigen::Vector3d& c = mesh.vertices.at(tri[2]);
        Eigen::Vector3d n = (b - a).cross(c - a);
        const double length = n.norm();
        n = length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
        append_vector(out, "  facet normal", n);
        out += "    outer loop\n";
        append_vector(out, "      vertex", a);
        append_vector(out, "      vertex", b);
        append_vector(out, "      vertex", c);
        out += "    endloop\n  endfacet\n";
    }
    out += "endsolid ";
    out += solid_name;
    out += '\n';
    return out;
}

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what, int error) {
    throw std::runtime_error("STL writer: cannot write '" + path.string() + "': " + what + ": " +
                             std::strerror(error));
}

// Writes `text` to a fresh temporary file beside `path`, fsyncs it and renames it onto `path`.
void write_atomically(const std::filesystem::path& path, const std::string& text) {
    std::string temp = path.string() + ".tmp-XXXXXX";
    const int fd = ::mkstemp(temp.data());
    if (fd < 0) fail(path, "cannot create temporary file " + temp, errno);
    const auto abandon = [&](const std::string& what) {
        const int error = errno;
        ::close(fd);
        ::unlink(temp.c_str());
        fail(path, what, error);
    };
    if (::fchmod(fd, 0644) != 0) abandon("fchmod");
    std::size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            abandon("write");
        }
        written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) abandon("fsync");
    if (::close(fd) != 0) {
        const int error = errno;
        ::unlink(temp.c_str());
        fail(path, "close", error);
    }
    if (::rename(temp.c_str(), path.c_str()) != 0) {
        const int error = errno;
        ::unlink(temp.c_str());
        fail(path, "rename from " + temp, error);
    }
}

}  // namespace

void write_stl_ascii(const std::filesystem::path& path, const TriangleMesh& mesh,
                     std::string_view solid_name) {
    write_atomically(path, stl_text(mesh, solid_name));
}

void write_baffle_stl(const std::filesystem::path& path, const BaffleStack& baffle,
                      const BaffleMeshOptions& options) {
    TriangleMesh mesh = mesh_baffle_stack(baffle, options);
    clip_to_bore(mesh, baffle.radius());
    write_stl_ascii(path, mesh, "baffle");
}

void write_baffle_stl(const std::filesystem::path& path, const HelicoidBaffle& baffle,
                      const BaffleMeshOptions& options) {
    write_baffle_stl(path, BaffleStack(baffle.params()), options);
}

void write_tube_stl(const std::filesystem::path& path, const Tube& tube, double angle_step_deg) {
    write_stl_ascii(path, mesh_tube(tube, angle_step_deg), "tube");
}

}  // namespace tribo::geometry
