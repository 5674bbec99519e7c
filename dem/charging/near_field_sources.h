#pragma once
// The sources of Eq. 22 (Section 2.3) for one configuration of the particles (one DEM step: the
// centres do not move between the contacts of a step). A cell list of cells at least r_cutoff
// wide gives the candidates within r_cutoff of a point (built at the first query, and only above
// cell_list_from sources: below that, testing every source is cheaper than building it); they
// are taken in ascending index, the order of the all-particle loop of near_field(), so the sums
// are bit-identical to it. The images of a source and the terms seen from a particle's centre
// are computed once, when first asked for, and then shared by every charge channel and every
// contact of that particle until the next reset.
#include "dem/charging/near_field.h"

#include <vector>

namespace tribo::charging {

class NearFieldSources {
public:
    // Above cell_list_from sources the queries go through the cell list (0: always).
    explicit NearFieldSources(std::size_t cell_list_from = 48) : cell_list_from_(cell_list_from) {}

    // positions[k] for every index k (e.g. engine slot); only `active` (ascending) are sources.
    // positions, baffle and tube (which may be null) must outlive the next reset, unchanged.
    void reset(const std::vector<Vec3>& positions, const std::vector<int>& active,
               const geometry::BaffleStack* baffle, const geometry::Tube* tube, const NearFieldSettings& settings);

    // Active indices other than skip within r_cutoff of x, ascending (cell list; the same set as
    // testing every active index).
    void sources_near(const Vec3& x, int skip, std::vector<int>& out);

    // The terms of Eq. 22 at the centre of active index `self`, its own charge left out.
    const std::vector<NearFieldTerm>& terms_at(int self);

private:
    std::size_t cell_list_from_;
    const geometry::BaffleStack* baffle_ = nullptr;
    const geometry::Tube* tube_ = nullptr;
    NearFieldSettings settings_;
    const std::vector<Vec3>* positions_ = nullptr;
    const std::vector<int>* active_ = nullptr;
    bool cells_built_ = false;
    // Cell list: the cell of (ix, iy, iz) is ix + nx (iy + ny iz); cell c holds
    // cell_members_[cell_start_[c] .. cell_start_[c + 1]), ascending.
    Vec3 origin_ = Vec3::Zero();
    double cell_ = 1.0;
    int nx_ = 1, ny_ = 1, nz_ = 1;
    std::vector<int> cell_start_, cell_members_, cell_fill_;
    // Memos, valid where the stamp equals generation_.
    long generation_ = 0;
    std::vector<long> image_stamp_, terms_stamp_;
    std::vector<Vec3> images_, tube_images_;
    std::vector<std::vector<NearFieldTerm>> terms_;
    std::vector<int> candidates_;  // scratch
    int cell_coordinate(double v, double lo, int n) const;
    void build_cells();
    void ensure_images(const std::vector<int>& sources);
};

}  // namespace tribo::charging
