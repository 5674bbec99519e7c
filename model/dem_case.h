#pragma once
// A DEM case file (TOML): species and counts, the charger, the feed and the run settings.
// Lengths are millimetres in the file (named *_mm) and metres here. Plain data: input/dem_case.h loads
// and validates it (every error names the file, the key and the value); the DEM, the reduced
// models and the studies read it.
#include "model/unpublished.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace tribo::model {

struct SpeciesSpec {
    std::string name;
    std::string material;
    double radius_m = 0.0;
    long long count = 0;
    bool has_initial_charge = false;  // initial_charge_C given in the case (else the parameter table's q0)
    double initial_charge_C = 0.0;
};

// Charging (Eqs. 12-19): the parameter tables are referenced, not copied (a user changes a value
// in one place). Each species is looked up by material and radius.
struct ChargingSpec {
    bool enabled = false;
    std::string species_parameters;  // Table 3 format (species_params.csv), resolved path
    std::string pair_parameters;     // Tables 4-6 format (pair_params.csv), resolved path
    std::vector<std::string> channels{"min", "avg", "max"};
    bool near_field = true;               // E_near of Eq. 22 in the transfer (Eq. 20)
    double near_field_cutoff_m = 0.045 / 4;  // 1/4 of the baffle length (Section 2.3)
    bool baffle_images = true;
    bool tube_images = false;             // option, off by default (issue text, reading notes)
    bool electrostatic_forces = false;    // q E_near on the motion; then exactly one channel
    long force_update_steps = 50;         // the forces are recomputed every this many steps
    // The paper's particle-wall contact area over ours, dA_paper / dA_ours. Eq. 16 makes kappa_c
    // proportional to 1/dA, so the area-consistent kappa_c,PW = kappa_c,PW(table) * this ratio.
    // 1: the tables as published. A declared unpublished input (cases/unpublished.toml).
    double wall_area_ratio = 1.0;
    // Its factor per material (name -> factor; absent: 1): Hertz areas go as E*^(-2/5) (Eq. 1 with
    // Eq. 11), so a model whose stiffness differs from ours by a different factor per material has
    // a different area ratio per material. A declared unpublished input per material.
    std::map<std::string, double> wall_area_factor;
    // Which kappa_c of particle-particle contacts (Tables 3-6, Eqs. 17-18): "paper" (as published)
    // or "area_consistent" (times dA_paper / dA_ours of the apparatus collision: study/calibration/area_consistent_kappa.h).
    std::string pp_kappa = "paper";
    // With area_consistent: each species' self ratio dA_paper / dA_ours (Eq. 19 over our collision),
    // by species name. Derived from the case by the study before a run (study/calibration/area_consistent_kappa_case.h), not read.
    std::map<std::string, double> pp_self_area_ratio;
};

// Readings of the contact law where the paper admits two (docs/reading-decisions.md).
struct ContactSpec {
    std::string shear_dashpot = "while_sticking";  // while_sticking | while_slipping | always | never (Eq. 9)
    // flat: r* = r for every wall contact (the paper's reading, reading notes); curved: the tube's
    // inside concave (r* = r R/(R - r)) and the baffle's rounded edges convex (r* = r (t/2)/(r + t/2)).
    std::string wall_curvature = "flat";
};

struct ChargerSpec {
    bool baffle = true;                     // false: the same tube without the baffle
    double pitch_angle_deg = 270.0;         // twist of the baffle over its height (Section 3.2)
    double baffle_height_m = 45e-3;         // Section 3.1
    double baffle_thickness_m = 1e-3;       // not published: 1 mm (reading notes)
    // Baffle segments in series (dem/geometry/baffle_stack.h): each a helicoid of the pitch over
    // baffle_height_m, segment k below segment k - 1 with its top edge turned by segment_angle_deg
    // from the bottom edge of the one above and segment_gap_m of bare tube between them.
    int baffle_segments = 1;
    double segment_angle_deg = 0.0;         // [deg]
    double segment_gap_m = 0.0;             // [m]
    double tube_inner_diameter_m = 19e-3;   // Section 3.1
    double tube_length_below_baffle_m = 0;  // not published: the tube ends at the (lowest) baffle's bottom
    double inlet_height_above_baffle_m = 10e-3;   // Section 3.2
    double collar_height_above_inlet_m = 20e-3;   // not published (reading notes)
    std::string wall_material = "Aluminium";
    // The baffle's contact surface: "helicoid", the exact solid (our engine), or "mesh", its
    // triangle mesh at baffle_mesh_step_deg, the surface the LIGGGHTS engine always gives LIGGGHTS
    // (dem/geometry/baffle_mesh.h). Ours on the mesh separates the mesh from the engine in the
    // cross-check (study/campaigns/crosscheck.h).
    std::string baffle_surface = "helicoid";
    double baffle_mesh_step_deg = 3.0;      // twist per z slice and face-normal turn per segment [deg]
};

// How the sample enters the charger (dem/run/insertion.h has the algorithms, docs/formats.md the keys).
//   plane:  a stream; particle k is due at t = k / rate_per_s, placed at the inlet plane, or, when the
//           plane has no room, in the slab z_inlet .. z_inlet + stream_height above it.
//   region: the whole sample generated at t = 0 without overlap above the baffle, released from rest.
//   holdup: a particle is due whenever fewer than target_holdup are inside (placed as in plane).
enum class FeedMode { plane, region, holdup };
enum class InletPosition { uniform };  // centres uniform over the disc of radius R - r (by area)

struct FeedSpec {
    FeedMode mode = FeedMode::plane;
    double rate_per_s = 50.0;      // particles per second (plane mode)
    double inlet_speed_m_s = 0.08; // downwards (Section 3.2)
    double inlet_lateral_speed_m_s = 0.0;  // std of a Gaussian on each horizontal velocity component
    InletPosition inlet_position = InletPosition::uniform;
    double stream_height_m = 20e-3;        // slab above the inlet plane; the loader's default: the collar height
    long long target_holdup = 0;           // holdup mode: particles kept inside (0 in the other modes)
    double region_solid_fraction = 0.3;    // region mode: per species, solid volume / volume its centres reach
};

inline const char* feed_mode_name(FeedMode m) {
    switch (m) {
        case FeedMode::region: return "region";
        case FeedMode::holdup: return "holdup";
        case FeedMode::plane: break;
    }
    return "plane";
}
inline const char* inlet_position_name(InletPosition) { return "uniform"; }

struct RunSpec {
    double dt_s = 0.0;               // 0: the default (Rayleigh time and the verify 1% rule)
    double max_time_s = 60.0;        // simulated time limit
    double holdup_interval_s = 1e-3; // sampling of the hold-up
    long vtk_every_steps = 0;        // 0: no VTK snapshots
    double impact_speed_bound_m_s = 2.0;  // speed at which the default dt keeps dA within 1%
    double stall_time_s = 2.0;       // particles inside but none left for this long: the charger clogged
};

// Seeds are whole numbers in [0, 2^63 - 1]: TOML's integer range, read without a double.
inline constexpr std::uint64_t max_seed = 9'223'372'036'854'775'807ULL;

struct DemCase {
    std::string path;
    std::string name;
    std::uint64_t seed = 1;
    std::string materials_path;  // resolved (relative paths are relative to the case file)
    std::vector<SpeciesSpec> species;
    ChargerSpec charger;
    FeedSpec feed;
    RunSpec run;
    ChargingSpec charging;
    ContactSpec contact;
    std::string unpublished_path;            // the declared unpublished inputs (empty: none declared)
    std::vector<InputValue> inputs;          // every declared input's value in force, with its origin

    long long total_particles() const {
        long long n = 0;
        for (const SpeciesSpec& s : species) n += s.count;
        return n;
    }
};

}  // namespace tribo::model
