#pragma once
// The DEM time-step loop: spheres of several species, static walls, velocity Verlet with rotation
// (Fig. 1), the Hertz-Mindlin contact law for particle-particle and particle-wall contacts, and
// the contact-area bookkeeping. The loop reads like the paper's algorithm (Section 2.3):
//   1. move (drift and first half kick)       2. find contacts (neighbour list, wall queries)
//   3. overlaps and area changes, contact forces; observers see each dA > 0 (charging slots in)
//   4. second half kick.
// Insertion and exit are the caller's (see charger_run.h). Single-threaded and deterministic:
// every loop runs in slot order.
#include "dem/contact/law.h"
#include "dem/engine/neighbour_list.h"
#include "dem/engine/pair_batch.h"
#include "dem/engine/pair_scan.h"
#include "model/species.h"
#include "dem/engine/tube_batch.h"
#include "dem/engine/wall_batch.h"
#include "dem/engine/walls.h"

#include <cstddef>
#include <vector>

namespace tribo::engine {

struct EngineSettings {
    double dt_s = 1e-6;
    Vec3 gravity{0.0, 0.0, -9.81};
    contact::ContactOptions contact;
    contact::DashpotVelocity dashpot_velocity = contact::DashpotVelocity::full_step_estimate;
    double skin_m = 0.0;          // neighbour-list skin; 0: half the smallest radius
    double wall_horizon_m = 0.0;  // walls farther than this are re-queried only after moving as far; 0: largest radius
    // The SIMD path of the contact kernels (lane_path.h): 0 the default (four lanes, in
    // AVX-512VL's 32 registers where the processor has them, else AVX2's; two without AVX2),
    // 2 SSE2, 4 AVX2, 8 AVX-512F. The results are bit-identical on every path.
    int lanes = 0;
};

struct EnergyAccount {
    double kinetic = 0.0, potential = 0.0, elastic_normal = 0.0, elastic_shear = 0.0;  // [J]
    double damping_work = 0.0, friction_work = 0.0;  // dissipated since the start [J]
    double stiffness_work = 0.0;  // put into shear springs by their overlap-dependent stiffness [J]
    double inflow = 0.0, outflow = 0.0;              // carried in by insertions, out by removals [J]
    double mechanical() const { return kinetic + potential + elastic_normal + elastic_shear; }
    // Constant in a closed system: mechanical + dissipated - stiffness work.
    double balance() const { return mechanical() + damping_work + friction_work - stiffness_work + outflow - inflow; }
};

// What the event bookkeeping needs of one evaluated contact (from a ContactStepResult or a lane).
struct ContactBooking {
    double overlap, area, area_increase;             // [m], [m^2], [m^2]
    double approach_speed;                           // [m/s]
    Vec3 relative_velocity;                          // of the contact points [m/s], used at first touch
    double damping_work, friction_work, stiffness_work;  // over this step [J]
};

class Engine {
public:
    // pair_table[si * n + sj]: particle-particle parameters; wall_table[si]: particle-wall, the
    // same for every wall part, or wall_table[c * n + si] with c a WallSet::CurvatureClass (size
    // 3 n) when the walls' curvature enters r* (Eq. 3 with the wall's radius).
    Engine(std::vector<model::Species> species, std::vector<contact::PairParameters> pair_table,
           std::vector<contact::PairParameters> wall_table, WallSet walls, EngineSettings settings);

    // The particle-wall parameters of a contact of species s on wall w at `part`.
    const contact::PairParameters& wall_parameters(int s, int w, int part) const {
        return wall_table_.size() == species_.size()
                   ? wall_table_[s]
                   : wall_table_[walls_.curvature_class(w, part) * species_.size() + s];
    }

    // Body forces beyond gravity and the contacts (none by default).
    void set_body_forces(BodyForces* forces) { body_forces_ = forces; }
    void set_observer(EngineObserver* observer) {
        observer_ = observer;
        if (observer_) observer_->attach(*this);
    }

    // Adds a particle (id chosen by the caller) at rest or moving; returns its slot.
    int insert(int species, int id, const Vec3& position, const Vec3& velocity,
               const Vec3& angular_velocity = Vec3::Zero());
    // True if a sphere of this species at `position` would overlap a particle or a wall.
    bool overlaps(int species, const Vec3& position) const;
    // Removes a particle (ends its open contacts as events). Its stats stay readable.
    void remove(int slot);
    void step();

    double time() const { return time_; }
    long steps() const { return steps_; }
    double dt() const { return settings_.dt_s; }
    const ParticleStore& particles() const { return p_; }
    const std::vector<model::Species>& species() const { return species_; }
    const WallSet& walls() const { return walls_; }
    const EngineSettings& settings() const { return settings_; }
    int active_count() const { return static_cast<int>(p_.active_slots.size()); }
    EnergyAccount energy() const;
    // The whole dynamic state (particles, contact states, neighbour list, time, tallies) for a
    // restart file. load_state on an engine built with the same species, tables, walls and
    // settings continues bit for bit as the engine that saved it would have.
    void save_state(StateWriter& w) const;
    // Throws std::runtime_error if the state read is not one this engine could have saved
    // (lengths, slot and species indices out of range): never used otherwise.
    void load_state(StateReader& r);
    template <class Archive, class Self>
    static void state_fields(Archive& a, Self& e);
    long contact_evaluations() const { return contact_evaluations_; }
    long neighbour_builds() const { return nlist_.builds(); }
    long wall_queries() const { return wall_queries_; }
    // Over the ended contacts during which neither body touched anything else: the largest
    // overlap divided by the deepest that energy allows (relative speed at first touch, plus one
    // particle weight pressing). Contacts shared with a third body have no such bound.

private:
    void pair_contacts();
    void wall_contacts();
    // The dissipated and stiffness work, summed in a local copy during a contact loop (the
    // compiler keeps it in registers; the same additions in the same order) and stored back.
    struct WorkTally {
        double damping = 0.0, friction = 0.0, stiffness = 0.0;  // [J]
    };
    // One queried wall of a particle: its contact in the block (m >= 0), or m < 0 for a contact
    // that ends; booked in query order.
    struct WallBooking {
        int slot, wall, part, m;
    };
    void book_wall(const WallBooking& e, WorkTally& work);
    // A contact between slot i and slot j (Wall: i and a wall, j unused) was evaluated this step.
    template <bool Wall>
    void begin_or_continue(ContactState& st, const ContactBooking& c, int i, int j, WorkTally& work);
    void end_event(ContactState& st, int i, int j, int wall, int part);
    double kinetic_and_potential(int slot) const;
    void check_loaded_state(double max_radius) const;

    std::vector<model::Species> species_;
    std::vector<contact::PairParameters> pair_table_, wall_table_;
    WallSet walls_;
    EngineSettings settings_;
    ParticleStore p_;
    NeighbourList nlist_;
    EngineObserver* observer_ = nullptr;
    BodyForces* body_forces_ = nullptr;
    double time_ = 0.0;
    long steps_ = 0;
    double max_radius_ = 0.0;
    bool rebuild_ = true;
    int n_walls_ = 0;
    std::vector<int> wall_part_at_touch_;  // [slot * walls + w]
    long contact_evaluations_ = 0, wall_queries_ = 0;
    WorkTally work_;  // since the start
    double inflow_ = 0.0, outflow_ = 0.0;
    LanePath lane_path_ = LanePath::sse2_2;
    PairBlock block_;        // scratch of pair_contacts()
    // Centre and radius of each slot, copied in the drift pass of step() so that the scan over
    // all pairs reads 32 bytes per sphere rather than its whole SphereMotion.
    std::vector<SphereCentre> centres_;
    // The (slot, wall) pairs that wall_contacts() must query this step, in slot then wall
    // order; found in the drift pass of step() while each centre is at hand.
    struct DueWall {
        int slot, wall;
    };
    std::vector<DueWall> due_walls_;
    WallBlock wall_block_;   // scratch of wall_contacts()
    TubeBatch tube_batch_;   // scratch of wall_contacts()
};

}  // namespace tribo::engine
