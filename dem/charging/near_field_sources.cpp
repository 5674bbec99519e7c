#include "dem/charging/near_field_sources.h"

#include <algorithm>
#include <cmath>

namespace tribo::charging {

namespace {
// Enough cells that a query visits few particles, few enough that an empty grid costs little.
int cell_budget(std::size_t active) { return std::max<int>(64, 8 * static_cast<int>(active)); }
}  // namespace

int NearFieldSources::cell_coordinate(double v, double lo, int n) const {
    const double c = std::floor((v - lo) / cell_);
    return c < 0.0 ? 0 : (c >= n - 1 ? n - 1 : static_cast<int>(c));
}

void NearFieldSources::reset(const std::vector<Vec3>& positions, const std::vector<int>& active,
                             const geometry::BaffleStack* baffle, const geometry::Tube* tube,
                             const NearFieldSettings& settings) {
    baffle_ = baffle;
    tube_ = tube;
    settings_ = settings;
    positions_ = &positions;
    ++generation_;
    if (terms_.size() < positions.size()) {
        image_stamp_.resize(positions.size(), 0);
        terms_stamp_.resize(positions.size(), 0);
        images_.resize(positions.size());
        tube_images_.resize(positions.size());
        terms_.resize(positions.size());
    }
    active_ = &active;
    cells_built_ = false;
}

void NearFieldSources::build_cells() {
    const std::vector<Vec3>& positions = *positions_;
    const std::vector<int>& active = *active_;
    cells_built_ = true;
    // Bounding box of the active centres; cells at least r_cutoff wide, so that a point's
    // sources lie in its own cell and the 26 around it.
    Vec3 lo = Vec3::Constant(0.0), hi = Vec3::Constant(0.0);
    if (!active.empty()) lo = hi = positions[active.front()];
    for (int k : active) lo = lo.cwiseMin(positions[k]), hi = hi.cwiseMax(positions[k]);
    const Vec3 extent = hi - lo;
    cell_ = std::max(settings_.cutoff_m, 1e-12);
    const auto count = [&](double e) { return 1.0 + std::floor(e / cell_); };
    if (!extent.allFinite()) {
        cell_ = 0.0;  // not finite: one cell holding everything
    } else {
        while (count(extent.x()) * count(extent.y()) * count(extent.z()) > cell_budget(active.size())) cell_ *= 2.0;
    }
    origin_ = lo;
    nx_ = cell_ > 0.0 ? static_cast<int>(count(extent.x())) : 1;
    ny_ = cell_ > 0.0 ? static_cast<int>(count(extent.y())) : 1;
    nz_ = cell_ > 0.0 ? static_cast<int>(count(extent.z())) : 1;
    const auto cell_of = [&](const Vec3& p) {
        if (cell_ == 0.0) return 0;
        return cell_coordinate(p.x(), origin_.x(), nx_) +
               nx_ * (cell_coordinate(p.y(), origin_.y(), ny_) + ny_ * cell_coordinate(p.z(), origin_.z(), nz_));
    };
    // Counting sort of the active indices by cell, stable: each cell's members stay ascending.
    cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ * nz_ + 1, 0);
    for (int k : active) ++cell_start_[cell_of(positions[k]) + 1];
    for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
    cell_members_.resize(active.size());
    cell_fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (int k : active) cell_members_[cell_fill_[cell_of(positions[k])]++] = k;
}

void NearFieldSources::sources_near(const Vec3& x, int skip, std::vector<int>& out) {
    out.clear();
    const double cut2 = settings_.cutoff_m * settings_.cutoff_m;
    if (active_->size() <= cell_list_from_) {
        for (int k : *active_)
            if (k != skip && ((*positions_)[k] - x).squaredNorm() <= cut2) out.push_back(k);
        return;
    }
    if (!cells_built_) build_cells();
    // The cells within r_cutoff, widened by far more than the rounding of x +- r_cutoff, so that
    // a source at exactly r_cutoff on a cell boundary is not lost.
    const double reach = settings_.cutoff_m * (1.0 + 1e-9) + 1e-12;
    const auto range = [&](double v, double lo, int n, int& a, int& b) {
        if (cell_ == 0.0) {
            a = b = 0;
            return;
        }
        a = cell_coordinate(v - reach, lo, n);
        b = cell_coordinate(v + reach, lo, n);
    };
    int x0, x1, y0, y1, z0, z1;
    range(x.x(), origin_.x(), nx_, x0, x1);
    range(x.y(), origin_.y(), ny_, y0, y1);
    range(x.z(), origin_.z(), nz_, z0, z1);
    for (int iz = z0; iz <= z1; ++iz)
        for (int iy = y0; iy <= y1; ++iy)
            for (int ix = x0; ix <= x1; ++ix) {
                const int c = ix + nx_ * (iy + ny_ * iz);
                for (int m = cell_start_[c]; m < cell_start_[c + 1]; ++m) {
                    const int k = cell_members_[m];
                    if (k != skip && ((*positions_)[k] - x).squaredNorm() <= cut2) out.push_back(k);
                }
            }
    std::sort(out.begin(), out.end());  // the order of the all-particle loop
}

void NearFieldSources::ensure_images(const std::vector<int>& sources) {
    const bool baffle = baffle_ && settings_.baffle_images, tube = tube_ && settings_.tube_images;
    if (!baffle && !tube) return;
    for (int k : sources) {
        if (image_stamp_[k] == generation_) continue;
        image_stamp_[k] = generation_;
        if (baffle) images_[k] = baffle_image(*baffle_, (*positions_)[k]);
        if (tube) tube_images_[k] = tube_image(*tube_, (*positions_)[k]);
    }
}

const std::vector<NearFieldTerm>& NearFieldSources::terms_at(int self) {
    if (terms_stamp_[self] == generation_) return terms_[self];
    terms_stamp_[self] = generation_;
    const Vec3& x = (*positions_)[self];
    sources_near(x, self, candidates_);
    ensure_images(candidates_);
    near_field_terms(x, *positions_, candidates_, self, baffle_, settings_, tube_, &images_, &tube_images_, terms_[self]);
    return terms_[self];
}

}  // namespace tribo::charging
