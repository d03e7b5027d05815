// HDF5 snapshots through PETSc's viewer with timestepping (datasets of shape (T, N[, bs])), the
// XDMF index that ParaView and VisIt open as a time series, and the restart reader.
// References: PETSc PetscViewerHDF5PushTimestepping/SetTimestep manual pages; XDMF3 (xdmf.org).
#include "io/hdf5_output.hpp"
#include <hdf5.h>
#include <cmath>
#include <cstdio>
#include <limits>
#include "physics/eos.hpp"

namespace csph {

static const char *const kFields[] = {"x", "u", "rho", "e", "p", "c", "m", "gamma"};
static const char *const kExact[] = {"rho_exact", "u_exact", "p_exact", "e_exact"};

static std::string Basename(const std::string &path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

static std::string XdmfPath(const std::string &h5) {
  const size_t dot = h5.find_last_of('.');
  return (dot == std::string::npos || h5.find('/', dot) != std::string::npos ? h5 : h5.substr(0, dot)) + ".xmf";
}

Hdf5Output::~Hdf5Output() {
  VecDestroy(&field_);
  VecDestroy(&geometry_);
  VecDestroy(&scalar_);
}

PetscErrorCode Hdf5Output::Setup(MPI_Comm comm, const std::string &path, const SPHContext *sph, const Scene &scene, const std::string &config,
                                 bool append) {
  PetscMPIInt rank;
  PetscFunctionBeginUser;
  comm_ = comm;
  path_ = path;
  sph_ = sph;
  scene_ = &scene;
  config_ = config;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(VecCreateMPI(comm, sph->n_owned(), sph->n_global, &field_)); // laid out like the state
  PetscCall(VecCreateMPI(comm, 3 * sph->n_owned(), 3 * sph->n_global, &geometry_));
  PetscCall(VecSetBlockSize(geometry_, 3));
  PetscCall(PetscObjectSetName((PetscObject)geometry_, "geometry"));
  PetscCall(VecCreateMPI(comm, rank ? 0 : 1, 1, &scalar_));
  times_.clear();
  if (append) PetscCall(Hdf5ReadTimes(comm, path, &times_));
  PetscFunctionReturn(0);
}

PetscErrorCode Hdf5Output::Write(Vec U, PetscReal t, PetscInt step, PetscReal dt) {
  const SPHContext *sph = sph_;
  const PetscInt k = count();
  PetscViewer v;
  const PetscScalar *u;
  PetscScalar *f;
  PetscFunctionBeginUser;
  PetscCall(PetscViewerHDF5Open(comm_, path_.c_str(), k == 0 ? FILE_MODE_WRITE : FILE_MODE_APPEND, &v));
  PetscCall(PetscViewerHDF5PushTimestepping(v));
  PetscCall(PetscViewerHDF5SetTimestep(v, k));

  // per-particle fields derived from the state
  Reference ref;
  ref.setup(*scene_, t);
  const bool exact = ref.valid_on(-PETSC_MAX_REAL, PETSC_MAX_REAL, nullptr); // NaN where it does not hold
  const PetscReal nan = std::numeric_limits<PetscReal>::quiet_NaN();
  const bool total = sph->scheme.energy == ENERGY_TOTAL;
  PetscCall(VecGetArrayRead(U, &u));
  for (int q = 0; q < 12; ++q) {
    PetscCall(VecGetArray(field_, &f));
    for (PetscInt i = 0; i < sph->n_owned(); ++i) { // this rank's particles; VecView writes its part
      const PetscScalar *s = u + NFIELDS * i;
      const PetscReal gamma = sph->own_gamma(sph->own_lo + i);
      const PetscReal e = total ? s[SW] - 0.5 * s[SU] * s[SU] : s[SW];
      const PetscReal rho = StateDensity(sph->scheme.evolve, s, sph->own_m(sph->own_lo + i));
      const PetscReal p = std::max(0.0, eos_pressure(gamma, rho, e));
      switch (q) {
      case 0: f[i] = s[SX]; break;
      case 1: f[i] = s[SU]; break;
      case 2: f[i] = rho; break;
      case 3: f[i] = e; break;
      case 4: f[i] = p; break;
      case 5: f[i] = eos_sound_speed(gamma, rho, p); break;
      case 6: f[i] = sph->own_m(sph->own_lo + i); break;
      case 7: f[i] = gamma; break;
      default: {
        const ReferenceState r = exact ? ref.sample(s[SX]) : ReferenceState{nan, nan, nan, nan, true};
        const PetscReal vals[4] = {r.rho, r.vacuum ? nan : r.u, r.p, r.vacuum ? nan : r.e};
        f[i] = vals[q - 8];
      }
      }
    }
    PetscCall(VecRestoreArray(field_, &f));
    PetscCall(PetscObjectSetName((PetscObject)field_, q < 8 ? kFields[q] : kExact[q - 8]));
    PetscCall(VecView(field_, v));
  }
  PetscCall(VecGetArray(geometry_, &f));
  for (PetscInt i = 0; i < sph->n_owned(); ++i) {
    f[3 * i] = u[NFIELDS * i + SX];
    f[3 * i + 1] = f[3 * i + 2] = 0;
  }
  PetscCall(VecRestoreArray(geometry_, &f));
  PetscCall(VecRestoreArrayRead(U, &u));
  PetscCall(VecView(geometry_, v));
  PetscCall(VecView(U, v)); // the evolved state itself (named "state"): the restart data
  const PetscReal scalars[3] = {t, (PetscReal)step, dt};
  const char *const scalar_names[3] = {"time", "step", "dt"};
  for (int q = 0; q < 3; ++q) {
    PetscInt lo;
    PetscCall(VecGetOwnershipRange(scalar_, &lo, nullptr));
    if (lo == 0) PetscCall(VecSetValue(scalar_, 0, scalars[q], INSERT_VALUES));
    PetscCall(VecAssemblyBegin(scalar_));
    PetscCall(VecAssemblyEnd(scalar_));
    PetscCall(PetscObjectSetName((PetscObject)scalar_, scalar_names[q]));
    PetscCall(VecView(scalar_, v));
  }
  PetscCall(PetscViewerHDF5PopTimestepping(v));
  if (k == 0) { // what the file is: scene, particles, boundaries, energy variable, configuration
    char *options;
    const PetscInt n = sph->n_global;
    PetscCall(PetscOptionsGetAll(nullptr, &options));
    PetscCall(PetscViewerHDF5WriteAttribute(v, "/", "scene", PETSC_STRING, scene_->name.c_str()));
    PetscCall(PetscViewerHDF5WriteAttribute(v, "/", "n", PETSC_INT, &n));
    PetscCall(PetscViewerHDF5WriteAttribute(v, "/", "bc_left", PETSC_STRING, BCTypes[sph->domain_left]));
    PetscCall(PetscViewerHDF5WriteAttribute(v, "/", "bc_right", PETSC_STRING, BCTypes[sph->domain_right]));
    PetscCall(PetscViewerHDF5WriteAttribute(v, "/", "energy", PETSC_STRING, EnergyModes[sph->scheme.energy]));
    PetscCall(PetscViewerHDF5WriteAttribute(v, "/", "evolve", PETSC_STRING, EvolveModes[sph->scheme.evolve]));
    const PetscInt faces_exact = sph->faces_exact; // the faces kept exactly since t = 0 (a restart may continue them)
    PetscCall(PetscViewerHDF5WriteAttribute(v, "/", "faces_exact", PETSC_INT, &faces_exact));
    PetscCall(PetscViewerHDF5WriteAttribute(v, "/", "config", PETSC_STRING, config_.c_str()));
    PetscCall(PetscViewerHDF5WriteAttribute(v, "/", "options", PETSC_STRING, options));
    PetscCall(PetscViewerHDF5WriteAttribute(v, "/", "version", PETSC_STRING, CSPH_VERSION));
    PetscCall(PetscFree(options));
  }
  PetscCall(PetscViewerDestroy(&v)); // closed: every complete snapshot stays readable
  times_.push_back({t, dt, step});
  PetscCall(WriteXdmf());
  PetscFunctionReturn(0);
}

// One Temporal collection, one Uniform grid per snapshot: Polyvertex topology, XYZ geometry
// (y = z = 0) and every field, each a HyperSlab of the (T, N[, 3]) datasets.
PetscErrorCode Hdf5Output::WriteXdmf() const {
  PetscMPIInt rank;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  if (rank) PetscFunctionReturn(0);
  const std::string xmf = XdmfPath(path_), tmp = xmf + ".tmp", h5 = Basename(path_);
  const long T = (long)times_.size(), N = (long)sph_->n;
  FILE *fp = std::fopen(tmp.c_str(), "w");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot write %s", tmp.c_str());
  std::fprintf(fp, "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"3.0\">\n <Domain>\n");
  std::fprintf(fp, "  <Grid Name=\"%s\" GridType=\"Collection\" CollectionType=\"Temporal\">\n", scene_->name.c_str());
  for (long k = 0; k < T; ++k) {
    std::fprintf(fp, "   <Grid Name=\"snapshot%ld\" GridType=\"Uniform\">\n    <Time Value=\"%.17g\"/>\n", k, (double)times_[k].t);
    std::fprintf(fp, "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%ld\" NodesPerElement=\"1\"/>\n", N);
    std::fprintf(fp, "    <Geometry GeometryType=\"XYZ\">\n     <DataItem ItemType=\"HyperSlab\" Dimensions=\"1 %ld 3\">\n", N);
    std::fprintf(fp, "      <DataItem Dimensions=\"3 3\" Format=\"XML\">%ld 0 0 1 1 1 1 %ld 3</DataItem>\n", k, N);
    std::fprintf(fp, "      <DataItem Dimensions=\"%ld %ld 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">%s:/geometry</DataItem>\n", T, N, h5.c_str());
    std::fprintf(fp, "     </DataItem>\n    </Geometry>\n");
    for (int q = 0; q < 12; ++q) { // the fields, then the exact solution (NaN where it does not hold)
      const char *name = q < 8 ? kFields[q] : kExact[q - 8];
      std::fprintf(fp, "    <Attribute Name=\"%s\" AttributeType=\"Scalar\" Center=\"Node\">\n     <DataItem ItemType=\"HyperSlab\" Dimensions=\"1 %ld\">\n", name, N);
      std::fprintf(fp, "      <DataItem Dimensions=\"3 2\" Format=\"XML\">%ld 0 1 1 1 %ld</DataItem>\n", k, N);
      std::fprintf(fp, "      <DataItem Dimensions=\"%ld %ld\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">%s:/%s</DataItem>\n", T, N, h5.c_str(), name);
      std::fprintf(fp, "     </DataItem>\n    </Attribute>\n");
    }
    std::fprintf(fp, "   </Grid>\n");
  }
  std::fprintf(fp, "  </Grid>\n </Domain>\n</Xdmf>\n");
  const bool ok = std::fflush(fp) == 0 && !std::ferror(fp);
  std::fclose(fp);
  PetscCheck(ok && std::rename(tmp.c_str(), xmf.c_str()) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "Cannot write %s", xmf.c_str());
  PetscFunctionReturn(0);
}

// Reads a whole 1-value-per-snapshot dataset (/time, /step, /dt) with the HDF5 C API.
static PetscErrorCode ReadSeries(PetscViewer v, const char *name, std::vector<double> *out) {
  hid_t file;
  PetscFunctionBeginUser;
  PetscCall(PetscViewerHDF5GetFileId(v, &file));
  const hid_t dset = H5Dopen2(file, name, H5P_DEFAULT);
  PetscCheck(dset >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "Not a csph snapshot file: no dataset %s", name);
  const hid_t space = H5Dget_space(dset);
  hsize_t dims[4] = {0, 0, 0, 0};
  const int rank = H5Sget_simple_extent_ndims(space);
  H5Sget_simple_extent_dims(space, dims, nullptr);
  hsize_t total = 1;
  for (int d = 0; d < rank; ++d) total *= dims[d];
  out->assign(total, 0.0);
  const herr_t status = H5Dread(dset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out->data());
  H5Sclose(space);
  H5Dclose(dset);
  PetscCheck(status >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_READ, "Cannot read dataset %s", name);
  PetscFunctionReturn(0);
}

PetscErrorCode Hdf5ReadTimes(MPI_Comm comm, const std::string &path, std::vector<SnapshotTime> *times) {
  PetscViewer v;
  std::vector<double> t, step, dt;
  PetscFunctionBeginUser;
  PetscCall(PetscViewerHDF5Open(comm, path.c_str(), FILE_MODE_READ, &v));
  PetscCall(ReadSeries(v, "/time", &t));
  PetscCall(ReadSeries(v, "/step", &step));
  PetscCall(ReadSeries(v, "/dt", &dt));
  PetscCall(PetscViewerDestroy(&v));
  PetscCheck(t.size() == step.size() && t.size() == dt.size(), comm, PETSC_ERR_FILE_UNEXPECTED, "%s: time, step and dt series differ in length", path.c_str());
  times->clear();
  for (size_t k = 0; k < t.size(); ++k) times->push_back({t[k], dt[k], (PetscInt)step[k]});
  PetscFunctionReturn(0);
}

PetscErrorCode Hdf5ReadSnapshot(MPI_Comm comm, const std::string &path, PetscInt K, const SPHContext *sph, Vec U, SnapshotTime *when, PetscInt *index,
                                PetscInt *count, bool *faces_exact) {
  std::vector<SnapshotTime> times;
  PetscViewer v;
  PetscInt n;
  char *bc_left, *bc_right, *energy, *evolve = nullptr;
  PetscBool has_evolve;
  PetscFunctionBeginUser;
  {
    FILE *fp = std::fopen(path.c_str(), "r");
    PetscCheck(fp, comm, PETSC_ERR_FILE_OPEN, "Cannot open the restart file %s", path.c_str());
    std::fclose(fp);
  }
  PetscCall(Hdf5ReadTimes(comm, path, &times));
  *count = (PetscInt)times.size();
  PetscCheck(*count > 0, comm, PETSC_ERR_FILE_UNEXPECTED, "The restart file %s holds no snapshot", path.c_str());
  const PetscInt k = K < 0 ? *count + K : K;
  PetscCheck(k >= 0 && k < *count, comm, PETSC_ERR_ARG_OUTOFRANGE, "The restart file %s holds snapshots 0..%" PetscInt_FMT ", not %" PetscInt_FMT, path.c_str(),
             *count - 1, K);
  PetscCall(PetscViewerHDF5Open(comm, path.c_str(), FILE_MODE_READ, &v));
  PetscCall(PetscViewerHDF5ReadAttribute(v, "/", "n", PETSC_INT, nullptr, &n));
  PetscCall(PetscViewerHDF5ReadAttribute(v, "/", "bc_left", PETSC_STRING, nullptr, &bc_left));
  PetscCall(PetscViewerHDF5ReadAttribute(v, "/", "bc_right", PETSC_STRING, nullptr, &bc_right));
  PetscCall(PetscViewerHDF5ReadAttribute(v, "/", "energy", PETSC_STRING, nullptr, &energy));
  PetscCall(PetscViewerHDF5HasAttribute(v, "/", "evolve", &has_evolve)); // files before -sph_evolve evolved the density
  if (has_evolve) PetscCall(PetscViewerHDF5ReadAttribute(v, "/", "evolve", PETSC_STRING, nullptr, &evolve));
  PetscBool has_faces;
  PetscInt file_faces = 0;
  PetscCall(PetscViewerHDF5HasAttribute(v, "/", "faces_exact", &has_faces));
  if (has_faces) PetscCall(PetscViewerHDF5ReadAttribute(v, "/", "faces_exact", PETSC_INT, nullptr, &file_faces));
  *faces_exact = file_faces != 0;
  const std::string left = bc_left, right = bc_right, file_energy = energy, file_evolve = has_evolve ? evolve : EvolveModes[EVOLVE_DENSITY];
  PetscCall(PetscFree(evolve));
  PetscCall(PetscFree(bc_left));
  PetscCall(PetscFree(bc_right));
  PetscCall(PetscFree(energy));
  PetscCheck(n == sph->n_global, comm, PETSC_ERR_USER_INPUT, "The restart file %s has %" PetscInt_FMT " particles, the scene %" PetscInt_FMT, path.c_str(), n,
             sph->n_global);
  PetscCheck(left == BCTypes[sph->domain_left] && right == BCTypes[sph->domain_right], comm, PETSC_ERR_USER_INPUT,
             "The restart file %s has boundaries %s|%s, the scene %s|%s", path.c_str(), left.c_str(), right.c_str(), BCTypes[sph->domain_left],
             BCTypes[sph->domain_right]);
  PetscCall(PetscViewerHDF5PushTimestepping(v));
  PetscCall(PetscViewerHDF5SetTimestep(v, k));
  // masses and gammas must match the scene's to the bit
  Vec field;
  const PetscScalar *f;
  PetscCall(VecCreateMPI(comm, sph->n_owned(), sph->n_global, &field)); // this rank's part, whatever the writer's ranks
  for (const char *name : {"m", "gamma"}) {
    PetscCall(PetscObjectSetName((PetscObject)field, name));
    PetscCall(VecLoad(field, v));
    PetscCall(VecGetArrayRead(field, &f));
    const PetscReal *mine = (name[0] == 'm' ? sph->m.data() : sph->gamma.data()) + sph->own_begin - sph->own_lo; // by global index
    PetscInt mismatch = sph->n_global; // the first mismatching global index, over all ranks
    for (PetscInt g = sph->own_lo; g < sph->own_hi && mismatch == sph->n_global; ++g)
      if (f[g - sph->own_lo] != mine[g]) mismatch = g;
    PetscCallMPI(MPIU_Allreduce(MPI_IN_PLACE, &mismatch, 1, MPIU_INT, MPI_MIN, comm));
    const bool owner = mismatch >= sph->own_lo && mismatch < sph->own_hi;
    PetscReal values[2] = {owner ? f[mismatch - sph->own_lo] : 0, owner ? mine[mismatch] : 0}; // the file's and the scene's, from the owner
    PetscCallMPI(MPIU_Allreduce(MPI_IN_PLACE, values, 2, MPIU_REAL, MPIU_SUM, comm));
    PetscCall(VecRestoreArrayRead(field, &f));
    PetscCheck(mismatch == sph->n_global, comm, PETSC_ERR_USER_INPUT,
               "The restart file %s does not match the scene: %s of particle %" PetscInt_FMT " is %.17g there, %.17g here", path.c_str(), name, mismatch,
               (double)values[0], (double)values[1]);
  }
  PetscCall(VecDestroy(&field));
  PetscCall(PetscObjectSetName((PetscObject)U, "state"));
  PetscCall(VecLoad(U, v));
  PetscCall(PetscViewerHDF5PopTimestepping(v));
  PetscCall(PetscViewerDestroy(&v));
  if (file_energy != EnergyModes[sph->scheme.energy]) { // the file evolved the other energy variable
    PetscScalar *u;
    const PetscReal sign = sph->scheme.energy == ENERGY_TOTAL ? 1.0 : -1.0;
    PetscCall(VecGetArray(U, &u));
    for (PetscInt i = 0; i < sph->n_owned(); ++i) u[NFIELDS * i + SW] += sign * 0.5 * u[NFIELDS * i + SU] * u[NFIELDS * i + SU];
    PetscCall(VecRestoreArray(U, &u));
  }
  if (file_evolve != EvolveModes[sph->scheme.evolve]) { // the file evolved the other density variable: rho <-> D = m/rho
    PetscScalar *u;
    PetscCall(VecGetArray(U, &u));
    for (PetscInt i = 0; i < sph->n_owned(); ++i) u[NFIELDS * i + SRHO] = sph->own_m(sph->own_lo + i) / u[NFIELDS * i + SRHO];
    PetscCall(VecRestoreArray(U, &u));
  }
  *when = times[k];
  *index = k;
  PetscFunctionReturn(0);
}

} // namespace csph
