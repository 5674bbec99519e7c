#include "dem/records/vtk_writer.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace tribo::records {

void write_vtk_particles(const std::string& path, const engine::Engine& e) {
    const auto& p = e.particles();
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        if (!out) throw std::runtime_error("cannot write VTK file " + path);
        out.precision(9);
        out << "# vtk DataFile Version 3.0\ntribo particles t = " << e.time() << " s\nASCII\nDATASET POLYDATA\n";
        out << "POINTS " << p.active_slots.size() << " double\n";
        for (int s : p.active_slots) {
            const auto& x = p.motion[s].position;
            out << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
        }
        out << "POINT_DATA " << p.active_slots.size() << "\nSCALARS radius_m double 1\nLOOKUP_TABLE default\n";
        for (int s : p.active_slots) out << p.radius[s] << '\n';
        out << "SCALARS species int 1\nLOOKUP_TABLE default\n";
        for (int s : p.active_slots) out << p.species[s] << '\n';
        out << "SCALARS id int 1\nLOOKUP_TABLE default\n";
        for (int s : p.active_slots) out << p.stats[s].id << '\n';
        out << "VECTORS velocity_m_s double\n";
        for (int s : p.active_slots) {
            const auto& v = p.motion[s].velocity;
            out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
        }
        if (!out) throw std::runtime_error("write failed for VTK file " + path);
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw std::runtime_error("cannot rename VTK file into place: " + path);
}

}  // namespace tribo::records
