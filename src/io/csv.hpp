// Final-state CSV (-final_csv FILE): one row per particle, left to right, written to a temporary
// name and renamed into place when complete, so a reader never sees a half-written file.
#pragma once
#include <petscsys.h>
#include <string>
#include <vector>

namespace csph {

struct CsvTable {
  std::vector<std::string> names;           // header, in order
  std::vector<std::vector<PetscReal>> cols; // one vector per column, equal lengths
};

// Writes with 17 significant digits (rank 0 only); NaN is written as "nan".
PetscErrorCode CsvWriteAtomic(MPI_Comm comm, const std::string &path, const CsvTable &table);
// True when a file can be created at path (checked before a run starts; the probe is removed).
bool CsvPathWritable(const std::string &path);

} // namespace csph
