#pragma once
// Particle snapshots as VTK XML unstructured grids (.vtu, binary: raw appended data, UInt64
// block headers, little-endian) and the .pvd series file that ParaView opens as one time series.
// Each particle is a vertex cell carrying its radius, species, id, velocity, the charge of every
// channel and its particle-wall and particle-particle contact counts so far. Both engines fill a
// ParticleSnapshot (our engine from its particle store, LIGGGHTS from the gathered atoms).
#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace tribo::records {

struct ParticleSnapshot {
    double t_s = 0.0;
    std::vector<Eigen::Vector3d> position, velocity;  // [m], [m/s]
    std::vector<double> radius;                       // [m]
    std::vector<int> species, id, n_pw_contacts, n_pp_contacts;
    std::vector<std::string> channels;                // "min", "avg", "max" (empty: no charging)
    std::vector<std::vector<double>> charge;          // [channel][particle] [C]
};

// Writes atomically (temporary file, then rename). Throws std::runtime_error naming the file.
void write_vtu(const std::string& path, const ParticleSnapshot& s);

// The series of snapshots (file names relative to the .pvd, with their times).
class PvdSeries {
public:
    void add(std::string file, double t_s) { entries_.emplace_back(std::move(file), t_s); }
    void write(const std::string& path) const;  // atomically
    std::size_t size() const { return entries_.size(); }

private:
    std::vector<std::pair<std::string, double>> entries_;
};

}  // namespace tribo::records
