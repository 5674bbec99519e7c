// Feasibility spike: LIGGGHTS (Debian libliggghts3 3.8.0) in-process under MPI.
// Not production code. Usage:
//   spike [--mode none|cpgl|nlist|fix] [--every N] [--steps N] [--n NPART]
//         [--mesh] [--screen]
// mode none : fix external pf/callback that only zeros fext (baseline)
// mode cpgl : callback invokes compute pair/gran/local (id delta) every N steps
//             (this re-runs the pair force loop with computeflag=0)
// mode nlist: callback walks force->pair->list itself (overlap from x, radius)
// mode fix  : same kernel, but from a custom Fix subclass injected into
//             Modify's public fix[] array (no fix external)
// mode hist : injected Fix that also asks PairGran for one extra per-contact
//             history double (previous overlap) -> dA per step, migrated and
//             kept across re-neighbouring by LIGGGHTS' fix contacthistory
// other flags: --mesh (bottom = STL plate via mesh/surface), --wall (read
//   compute wall/gran/local on the mesh), --chunk K (driver loop of
//   "run K pre no post no"), --nocheck (hist without the map cross-check),
//   --warmup N (steps before the timed run, default 30000)
// Build: mpicxx -std=c++20 -O2 -DOMPI_SKIP_MPICXX=1 -isystem /usr/include/liggghts
//          spike.cpp -o spike -lliggghts     (or the CMakeLists.txt here)
// In cpgl/nlist/fix a toy antisymmetric charge exchange runs per contact
// using fix property/atom "tq" (forward comm) and "tdq" (reverse comm).
#include <mpi.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

#include "library.h"
#include "lammps.h"
#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "fix.h"
#include "fix_external.h"
#include "fix_property_atom.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair.h"
#include "pair_gran.h"  // compiles with the packaged headers; fix_wall_gran.h does not
#include "update.h"

using namespace LAMMPS_NS;

namespace {

struct Ctx {
  LAMMPS *lmp = nullptr;
  std::string mode = "none";
  int every = 1;
  int me = 0;
  // stats
  long ncalls = 0, nexch = 0;
  double sum_contacts = 0, sum_delta = 0, max_delta = 0;
  double t_kernel = 0;
  long migrated = 0;
  bool wall = false;
  // mode hist: per-contact previous overlap kept in an extra contact-history
  // slot requested by our Fix (Fix::n_history_extra), cross-checked on the
  // side against a map keyed by the tag pair (valid on 1 rank only)
  Fix *tribofix = nullptr;
  std::unordered_map<unsigned long long, double> prev_map;
  double sum_dA_hist = 0, sum_dA_map = 0;
  long n_mismatch = 0, n_grow = 0;
  bool check = true;  // --nocheck: skip the map cross-check (timing)  // also read compute wall/gran/local (mesh walls only)
  double sum_wall = 0, sum_wall_delta = 0;  // atoms seen with lastrank != me (property migrated)
  bool tagcopy_ok = true;
};

FixPropertyAtom *find_prop(LAMMPS *lmp, const char *id) {
  int i = lmp->modify->find_fix(id);
  if (i < 0) return nullptr;
  return dynamic_cast<FixPropertyAtom *>(lmp->modify->fix[i]);
}

// toy antisymmetric exchange for contact (i,j) with overlap delta
inline double toy_dq(int ti, int tj, double qi, double qj, double delta) {
  double s = (ti < tj) ? 1.0 : (ti > tj ? -1.0 : 0.0);
  return delta * (1e-9 * s + 1e-3 * (qj - qi));
}

// Bookkeeping that proves property/atom values travel with atoms.
void check_migration(Ctx &c) {
  LAMMPS *lmp = c.lmp;
  FixPropertyAtom *tc = find_prop(lmp, "tagcopy");
  FixPropertyAtom *lr = find_prop(lmp, "lastrank");
  double *tcv = tc->vector_atom, *lrv = lr->vector_atom;  // refetch: may realloc
  int *tag = lmp->atom->tag;
  for (int i = 0; i < lmp->atom->nlocal; i++) {
    if (tcv[i] == 0.0) tcv[i] = tag[i];  // first sighting (default 0)
    else if (tcv[i] != tag[i]) c.tagcopy_ok = false;
    if (lrv[i] >= 0 && (int)lrv[i] != c.me) c.migrated++;
    lrv[i] = c.me;
  }
}

// One contact-charging pass. Pairs come either from the neighbour list or
// from compute pair/gran/local rows; each physical contact is applied once
// globally (rule of compute pair/gran/local for newton off: if j is a ghost,
// the proc with tag[i] > tag[j] owns the pair), +d to i and -d to j (ghost
// slots are summed back to owners by reverse comm) => exact conservation.
void charge_pass(Ctx &c) {
  double t0 = MPI_Wtime();
  LAMMPS *lmp = c.lmp;
  Atom *atom = lmp->atom;
  FixPropertyAtom *fq = find_prop(lmp, "tq");
  FixPropertyAtom *fdq = find_prop(lmp, "tdq");
  fq->do_forward_comm();  // ghost charges current
  double *q = fq->vector_atom, *dq = fdq->vector_atom;
  int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) dq[i] = 0.0;
  double **x = atom->x, *r = atom->radius;
  int *type = atom->type, *tag = atom->tag;
  long ncont = 0;
  double sdel = 0, mdel = 0;

  auto apply = [&](int i, int j, double delta) {
    double d = toy_dq(type[i], type[j], q[i], q[j], delta);
    dq[i] += d;
    dq[j] -= d;
    ncont++;
    sdel += delta;
    if (delta > mdel) mdel = delta;
  };

  if (c.mode == "cpgl") {
    Compute *cp = lmp->modify->compute[lmp->modify->find_compute("cpgl")];
    double **a = (double **)lammps_extract_compute(lmp, "cpgl", 2, 2);
    int rows = cp->size_local_rows;  // not reachable through the C API
    // columns for "id delta": id1 id2 periodicflag delta
    for (int k = 0; k < rows; k++) {
      int i = atom->map((int)a[k][0]);
      int j = atom->map((int)a[k][1]);
      if (i < 0 || j < 0) continue;  // should not happen
      apply(i, j, a[k][3]);
    }
  } else if (c.mode == "hist") {
    auto *pg = dynamic_cast<PairGran *>(lmp->force->pair);
    const int off = pg->fix_extra_dnum_index(c.tribofix);
    const int dnum = pg->dnum();
    NeighList *list = lmp->force->pair->list;
    double **firsthist = list->listgranhistory->firstdouble;
    std::unordered_map<unsigned long long, double> now;
    for (int ii = 0; ii < list->inum; ii++) {
      int i = list->ilist[ii];
      int *jl = list->firstneigh[i];
      double *hist_i = firsthist[i];
      for (int jj = 0; jj < list->numneigh[i]; jj++) {
        int j = jl[jj] & NEIGHMASK;
        double &prev = hist_i[dnum * jj + off];
        double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1],
               dz = x[i][2] - x[j][2];
        double rs = r[i] + r[j], rsq = dx * dx + dy * dy + dz * dz;
        if (rsq >= rs * rs) { prev = 0.0; continue; }  // keep every copy current
        double delta = rs - std::sqrt(rsq);
        double dA = M_PI * r[i] * r[j] / rs * std::max(0.0, delta - prev);
        prev = delta;
        if (j >= nlocal && tag[i] <= tag[j]) continue;  // charge once globally
        if (c.check) {
          unsigned long long key = ((unsigned long long)std::min(tag[i], tag[j]) << 32) |
                                   (unsigned)std::max(tag[i], tag[j]);
          auto it = c.prev_map.find(key);
          double pm = it == c.prev_map.end() ? 0.0 : it->second;
          double dAm = M_PI * r[i] * r[j] / rs * std::max(0.0, delta - pm);
          now[key] = delta;
          c.sum_dA_map += dAm;
          if (std::fabs(dA - dAm) > 1e-6 * (dA + dAm) + 1e-30) c.n_mismatch++;
        }
        c.sum_dA_hist += dA;
        if (dA > 0) c.n_grow++;
        // pair_transfer-like relaxation driven by dA (antisymmetric)
        double Si = 4 * M_PI * r[i] * r[i], Sj = 4 * M_PI * r[j] * r[j];
        double inv = 1 / Si + 1 / Sj;
        double D = q[i] / Si - q[j] / Sj - 1e-5 * ((type[i] < type[j]) - (type[i] > type[j]));
        double d = -D * -std::expm1(-1e3 * dA * inv) / inv;
        dq[i] += d;
        dq[j] -= d;
        ncont++;
        sdel += delta;
        mdel = std::max(mdel, delta);
      }
    }
    c.prev_map.swap(now);
  } else {
    NeighList *list = lmp->force->pair->list;
    for (int ii = 0; ii < list->inum; ii++) {
      int i = list->ilist[ii];
      int *jl = list->firstneigh[i];
      int jn = list->numneigh[i];
      for (int jj = 0; jj < jn; jj++) {
        int j = jl[jj] & NEIGHMASK;
        if (j >= nlocal && tag[i] <= tag[j]) continue;  // newton off dedup
        double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1],
               dz = x[i][2] - x[j][2];
        double rs = r[i] + r[j];
        double rsq = dx * dx + dy * dy + dz * dz;
        if (rsq >= rs * rs) continue;
        apply(i, j, rs - std::sqrt(rsq));
      }
    }
  }
  if (c.wall) {
    // wall/gran/local rows (mesh walls only): meshidx triid tag delta.
    // Each row is a local particle; wall = charge reservoir (not conserved).
    Compute *cw = lmp->modify->compute[lmp->modify->find_compute("cwl")];
    double **a = (double **)lammps_extract_compute(lmp, "cwl", 2, 2);
    for (int k = 0; k < cw->size_local_rows; k++) {
      c.sum_wall += 1;
      c.sum_wall_delta += a[k][3];
    }
  }
  fdq->do_reverse_comm();  // ghost dq -> owners (+=)
  for (int i = 0; i < nlocal; i++) q[i] += dq[i];
  c.nexch++;
  c.sum_contacts += ncont;
  c.sum_delta += sdel;
  if (mdel > c.max_delta) c.max_delta = mdel;
  c.t_kernel += MPI_Wtime() - t0;
}

void callback(void *ptr, bigint step, int nlocal, int * /*tag*/,
              double ** /*x*/, double **fext) {
  Ctx &c = *static_cast<Ctx *>(ptr);
  c.ncalls++;
  // fexternal is persistent and added to f every napply steps: must be set
  for (int i = 0; i < nlocal; i++) fext[i][0] = fext[i][1] = fext[i][2] = 0.0;
  if (c.mode == "none") return;
  if (step % c.every) return;
  check_migration(c);
  charge_pass(c);
}

// A user Fix compiled outside the library (Fix symbols are exported).
class FixTriboSpike : public Fix {
 public:
  Ctx *c;
  FixTriboSpike(LAMMPS *lmp, int narg, char **arg, Ctx *ctx)
      : Fix(lmp, narg, arg), c(ctx) {}
  int setmask() override { return FixConst::POST_FORCE; }
  // one extra per-contact double in fix contacthistory, symmetric ("0")
  int n_history_extra() override { return c->mode == "hist" ? 1 : 0; }
  bool history_args(char **args) override {
    args[0] = (char *)"tribo_delta_prev";
    args[1] = (char *)"0";
    return true;
  }
  void post_force(int) override {
    if (update->ntimestep % c->every) return;
    c->ncalls++;
    check_migration(*c);
    charge_pass(*c);
  }
};

// Inject a Fix object: Modify::fix_map is private, but fix/fmask/nfix/maxfix
// are public. Modify::init() (run at every "run") rebuilds the call lists.
void inject_fix(LAMMPS *lmp, Fix *f) {
  Modify *m = lmp->modify;
  if (m->nfix == m->maxfix) {
    m->maxfix += 4;
    m->fix = (Fix **)lmp->memory->srealloc(m->fix, m->maxfix * sizeof(Fix *),
                                            "modify:fix");
    lmp->memory->grow(m->fmask, m->maxfix, "modify:fmask");
  }
  m->fix[m->nfix] = f;
  m->fmask[m->nfix] = f->setmask();
  m->nfix++;
  f->post_create();
}

void cmd(void *lmp, const std::string &s) { lammps_command(lmp, (char *)s.c_str()); }

void write_plate_stl(const char *fn, double h) {
  FILE *fp = fopen(fn, "w");
  fprintf(fp, "solid plate\n");
  const double t[2][3][3] = {{{-h, -h, 0}, {h, -h, 0}, {h, h, 0}},
                             {{-h, -h, 0}, {h, h, 0}, {-h, h, 0}}};
  for (auto &tri : t) {
    fprintf(fp, " facet normal 0 0 1\n  outer loop\n");
    for (auto &v : tri) fprintf(fp, "   vertex %g %g %g\n", v[0], v[1], v[2]);
    fprintf(fp, "  endloop\n endfacet\n");
  }
  fprintf(fp, "endsolid plate\n");
  fclose(fp);
}

}  // namespace

int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  Ctx c;
  int nsteps = 5000, npart = 500, nwarm = 30000, chunk = 0;
  bool mesh = false, screen = false, unfix = false;
  for (int a = 1; a < argc; a++) {
    std::string s = argv[a];
    if (s == "--mode") c.mode = argv[++a];
    else if (s == "--every") c.every = atoi(argv[++a]);
    else if (s == "--steps") nsteps = atoi(argv[++a]);
    else if (s == "--warmup") nwarm = atoi(argv[++a]);
    else if (s == "--n") npart = atoi(argv[++a]);
    else if (s == "--mesh") mesh = true;
    else if (s == "--wall") c.wall = true;
    else if (s == "--nocheck") c.check = false;
    else if (s == "--unfix") unfix = true;
    else if (s == "--chunk") chunk = atoi(argv[++a]);
    else if (s == "--screen") screen = true;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &c.me);
  int nprocs;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  if (c.me == 0 && mesh) write_plate_stl("/tmp/spike_plate.stl", 0.0159);
  MPI_Barrier(MPI_COMM_WORLD);

  // "-screen stdout" would create a FILE named stdout: omit the flag instead.
  // "-screen none" segfaults (Region::reset_random fprintf(screen=NULL) at
  // insert/pack setup): use /dev/null.
  const char *largs[] = {"spike", "-log", "none", "-screen", "/dev/null"};
  void *h = nullptr;
  lammps_open(screen ? 3 : 5, (char **)largs, MPI_COMM_WORLD, &h);
  c.lmp = static_cast<LAMMPS *>(h);

  // ---- model setup (SI units) ----
  const double R = 0.015;  // cylinder radius [m]
  cmd(h, "atom_style granular");
  cmd(h, "atom_modify map array");
  cmd(h, "boundary f f f");
  cmd(h, "newton off");
  cmd(h, "communicate single vel yes");
  cmd(h, "units si");
  cmd(h, "region box block -0.016 0.016 -0.016 0.016 -0.001 0.08 units box");
  cmd(h, "create_box 2 box");
  cmd(h, "neighbor 0.0008 bin");
  cmd(h, "neigh_modify delay 0");
  cmd(h, "fix m1 all property/global youngsModulus peratomtype 5.e8 5.e8");
  cmd(h, "fix m2 all property/global poissonsRatio peratomtype 0.46 0.46");
  cmd(h, "fix m3 all property/global coefficientRestitution peratomtypepair 2 0.9 0.85 0.85 0.8");
  cmd(h, "fix m4 all property/global coefficientFriction peratomtypepair 2 0.3 0.35 0.35 0.4");
  cmd(h, "pair_style gran model hertz tangential history");
  cmd(h, "pair_coeff * *");
  cmd(h, "timestep 2.0e-6");
  cmd(h, "fix grav all gravity 9.81 vector 0.0 0.0 -1.0");
  if (mesh) {
    cmd(h, "fix plate all mesh/surface file /tmp/spike_plate.stl type 1");
    cmd(h, "fix bot all wall/gran model hertz tangential history mesh n_meshes 1 meshes plate");
  } else {
    cmd(h, "fix bot all wall/gran model hertz tangential history primitive type 1 zplane 0.0");
  }
  cmd(h, "fix cyl all wall/gran model hertz tangential history primitive type 1 zcylinder " +
             std::to_string(R) + " 0. 0.");
  // per-atom user data: must exist before particles are created
  cmd(h, "fix tq all property/atom tribocharge scalar yes yes no 0.");   // fwd comm
  cmd(h, "fix tdq all property/atom tribodq scalar no no yes 0.");       // rev comm
  cmd(h, "fix tagcopy all property/atom tagcopy scalar no no no 0.");
  cmd(h, "fix lastrank all property/atom lastrank scalar no no no -1.");
  cmd(h, "fix pts1 all particletemplate/sphere 15485863 atom_type 1 density constant 2200 radius constant 0.00159");
  cmd(h, "fix pts2 all particletemplate/sphere 15485867 atom_type 2 density constant 2200 radius constant 0.00159");
  cmd(h, "fix pdd all particledistribution/discrete 32452843 2 pts1 0.5 pts2 0.5");
  cmd(h, "region ins cylinder z 0. 0. 0.0135 0.002 0.055 units box");
  cmd(h, "fix ins all insert/pack seed 32452867 distributiontemplate pdd vel constant 0. 0. -0.3 "
         "insert_every once overlapcheck yes all_in yes particles_in_region " +
             std::to_string(npart) + " region ins");
  cmd(h, "fix integr all nve/sphere");
  if (c.mode == "cpgl") cmd(h, "compute cpgl all pair/gran/local id delta");
  if (c.wall) cmd(h, "compute cwl all wall/gran/local id delta");
  if (c.mode == "fix" || c.mode == "hist") {
    // must happen before the first run: PairGran::init_style sizes the
    // contact history (dnum) once, from the fixes present at that moment
    const char *fa[] = {"tribo", "all", "tribo/spike"};
    c.tribofix = new FixTriboSpike(c.lmp, 3, (char **)fa, &c);
    inject_fix(c.lmp, c.tribofix);
  } else {
    cmd(h, "fix ext all external pf/callback 1 1");
    int ifix = c.lmp->modify->find_fix("ext");
    auto *fe = dynamic_cast<FixExternal *>(c.lmp->modify->fix[ifix]);
    fe->set_callback(callback, &c);
  }
  cmd(h, "thermo 1000");
  cmd(h, "thermo_modify lost ignore norm no");

  // warm-up: insertion + let the bed collapse and form contacts
  double t0 = MPI_Wtime();
  cmd(h, "run " + std::to_string(nwarm));
  cmd(h, "unfix ins");
  double t1 = MPI_Wtime();
  if (chunk > 0) {  // driver-side loop: many short runs without setup
    cmd(h, "run " + std::to_string(chunk));  // one full setup first
    for (int done = chunk; done < nsteps; done += chunk)
      cmd(h, "run " + std::to_string(chunk) + " pre no post no");
  } else {
    cmd(h, "run " + std::to_string(nsteps));
  }
  double t2 = MPI_Wtime();
  if (unfix && c.tribofix) {  // delete the injected fix through the normal command
    long before = c.ncalls;
    cmd(h, "unfix tribo");
    c.tribofix = nullptr;
    cmd(h, "run 100");
    if (c.me == 0) printf("  after unfix: %ld further calls (expect 0)\n", c.ncalls - before);
  }

  // ---- results ----
  int natoms = lammps_get_natoms(h);
  FixPropertyAtom *fq = find_prop(c.lmp, "tq");
  double qloc = 0, qabs = 0;
  for (int i = 0; i < c.lmp->atom->nlocal; i++) {
    qloc += fq->vector_atom[i];
    qabs += std::fabs(fq->vector_atom[i]);
  }
  double qsum, qabssum, cont, tk, tkmax;
  long mig;
  int ok = c.tagcopy_ok, okall;
  MPI_Reduce(&qloc, &qsum, 1, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  MPI_Reduce(&qabs, &qabssum, 1, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  MPI_Reduce(&c.sum_contacts, &cont, 1, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  MPI_Reduce(&c.t_kernel, &tk, 1, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  MPI_Reduce(&c.t_kernel, &tkmax, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
  MPI_Reduce(&c.migrated, &mig, 1, MPI_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
  long mism = 0;
  MPI_Reduce(&c.n_mismatch, &mism, 1, MPI_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
  MPI_Reduce(&ok, &okall, 1, MPI_INT, MPI_MIN, 0, MPI_COMM_WORLD);

  // per-atom positions gathered by tag (C API; needs consecutive tags + map)
  std::vector<double> xall(3 * (size_t)natoms);
  lammps_gather_atoms(h, "x", 1, 3, xall.data());
  double zmax = 0, rmax = 0;
  for (int i = 0; i < natoms; i++) {
    zmax = std::max(zmax, xall[3 * i + 2]);
    rmax = std::max(rmax, std::hypot(xall[3 * i], xall[3 * i + 1]));
  }

  if (c.me == 0) {
    long ne = std::max(1L, c.nexch);
    printf("mode=%s np=%d every=%d natoms=%d mesh=%d chunk=%d\n", c.mode.c_str(),
           nprocs, c.every, natoms, (int)mesh, chunk);
    printf("  warmup %d steps: %.2f s  | main %d steps: %.2f s -> %.0f steps/s\n",
           nwarm, t1 - t0, nsteps, t2 - t1, nsteps / (t2 - t1));
    printf("  charge passes/rank0=%ld  contacts/pass(global)=%.1f  max_delta=%.3g m\n",
           c.nexch, cont / ne, c.max_delta);
    if (c.wall)
      printf("  rank0 mesh-wall contacts/pass=%.1f mean wall delta=%.3g m\n",
             c.sum_wall / ne, c.sum_wall > 0 ? c.sum_wall_delta / c.sum_wall : 0.0);
    if (c.mode == "hist")
      printf("  rank0 sum dA hist=%.4e map=%.4e m^2, growing=%ld, mismatches(all ranks)=%ld\n",
             c.sum_dA_hist, c.sum_dA_map, c.n_grow, mism);
    printf("  kernel time: sum over ranks %.3f s, max rank %.3f s (%.1f us/pass/rank)\n", tk,
           tkmax, 1e6 * tk / nprocs / ne);
    printf("  total q = %.3e  sum|q| = %.3e  (conservation ratio %.1e)\n", qsum,
           qabssum, qabssum > 0 ? std::fabs(qsum) / qabssum : 0.0);
    printf("  property/atom migration: atoms seen after migrating=%ld tagcopy_ok=%d\n",
           mig, okall);
    printf("  gathered x: zmax=%.4f m  max radial=%.5f m (wall R-r=%.5f)\n", zmax,
           rmax, R - 0.00159);
  }
  lammps_close(h);
  MPI_Finalize();
  return 0;
}
