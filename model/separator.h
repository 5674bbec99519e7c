#pragma once
// A free-fall separator file (cases/separator/*.toml), as plain data in SI units: the plates, the
// collection bins, the inlet and the air (input/separator_file.h loads and checks it; separator/
// computes with it).
#include <cstdint>
#include <string>
#include <vector>

namespace tribo::model {

struct SeparatorSpec {
    std::string source_file;
    double voltage_V = 0.0;           // positive electrode (x > 0) minus negative electrode
    double gap_m = 0.0, length_m = 0.0, drop_to_bins_m = 0.0;
    std::vector<double> bin_edges_m;  // increasing, across x at the bins
    double inlet_speed_m_s = 0.0;     // downward speed at the plates' upper edge
    double inlet_width_m = 0.0;       // particles enter uniformly across [-w/2, w/2]
    std::uint64_t seed = 0;           // of the entry positions
    std::string drag = "none";        // none, stokes, schiller_naumann
    double air_viscosity_Pa_s = 1.81e-5, air_density_kg_m3 = 1.204;
};

}  // namespace tribo::model
