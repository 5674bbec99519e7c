#pragma once
// Modelling choices where the paper admits two readings (see docs/reading-decisions.md).

namespace tribo::contact {

// When the shear dashpot of Eq. 9 acts.
enum class ShearDashpot {
    while_sticking,  // default: zero during Coulomb slip (PFC slip-cut, Yade); reading notes
    while_slipping,  // Eq. 9 as printed ("if slipping")
    always,
    never,
};

// When a normal contact ends.
enum class ContactEnd {
    zero_overlap,  // default: the force may become attractive just before separation; e_n equals the input e
    no_tension,    // the normal force is clipped at zero, so the contact is force-free once it would pull
};

// Which velocity the dashpots see in the velocity Verlet step of Fig. 1.
enum class DashpotVelocity {
    half_step,           // Fig. 1 as printed: v(t + dt/2); first order once damping acts
    full_step_estimate,  // v(t) + a(t) dt, an estimate of v(t + dt); second order
};

struct ContactOptions {
    ShearDashpot shear_dashpot = ShearDashpot::while_sticking;
    ContactEnd contact_end = ContactEnd::zero_overlap;
};

}  // namespace tribo::contact
