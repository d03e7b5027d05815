// HDF5 time series of the particle state through PETSc's HDF5 viewer (one file, one timestep per
// snapshot), its XDMF index, and reading a snapshot back for restart (docs/output.md).
// References: PETSc PetscViewerHDF5 manual pages; XDMF3 model and format (xdmf.org).
#pragma once
#include <petscviewerhdf5.h>
#include <string>
#include <vector>
#include "scene/reference.hpp"
#include "sph/sph.hpp"

namespace csph {

struct SnapshotTime {
  PetscReal t, dt; // dt: the step the integrator takes next
  PetscInt step;
};

class Hdf5Output {
public:
  ~Hdf5Output();
  // path FILE.h5; XDMF index FILE.xmf beside it. With append, snapshots are added after the
  // ones already in the file (restart into the same file); otherwise the file is created anew
  // at the first snapshot.
  PetscErrorCode Setup(MPI_Comm comm, const std::string &path, const SPHContext *sph, const Scene &scene, const std::string &config, bool append);
  // Opens the file, appends one snapshot (fields, the state Vec, time, step, dt), closes it,
  // then rewrites the XDMF index (to a temporary name, renamed into place).
  PetscErrorCode Write(Vec U, PetscReal t, PetscInt step, PetscReal dt);
  PetscInt count() const { return (PetscInt)times_.size(); }
  const std::string &path() const { return path_; }

private:
  PetscErrorCode WriteXdmf() const;
  MPI_Comm comm_ = MPI_COMM_NULL;
  std::string path_, config_;
  const SPHContext *sph_ = nullptr;
  const Scene *scene_ = nullptr;
  std::vector<SnapshotTime> times_;
  Vec field_ = nullptr, geometry_ = nullptr, scalar_ = nullptr;
};

// Snapshot K (negative: counted from the end, -1 = the last) of FILE.h5 into U (the layout of
// sph's -sph_energy and -sph_evolve). Refuses a file whose particles, masses, gammas or boundaries
// differ from sph. *faces_exact: whether the file's run kept the particles' faces exactly since t = 0.
PetscErrorCode Hdf5ReadSnapshot(MPI_Comm comm, const std::string &path, PetscInt K, const SPHContext *sph, Vec U, SnapshotTime *when,
                                PetscInt *index, PetscInt *count, bool *faces_exact);

// The time values of all snapshots of FILE.h5.
PetscErrorCode Hdf5ReadTimes(MPI_Comm comm, const std::string &path, std::vector<SnapshotTime> *times);

} // namespace csph
