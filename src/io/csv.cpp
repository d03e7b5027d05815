// CSV output, written atomically: FILE.tmp.<pid>, flushed and closed, then renamed to FILE.
// References: POSIX rename(2) (atomic replacement within one file system).
#include "io/csv.hpp"
#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace csph {

PetscErrorCode CsvWriteAtomic(MPI_Comm comm, const std::string &path, const CsvTable &table) {
  PetscMPIInt rank;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank) PetscFunctionReturn(0);
  const std::string tmp = path + ".tmp." + std::to_string((long)getpid());
  FILE *fp = std::fopen(tmp.c_str(), "w");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot write %s (for %s)", tmp.c_str(), path.c_str());
  for (size_t k = 0; k < table.names.size(); ++k) std::fprintf(fp, "%s%s", k ? "," : "", table.names[k].c_str());
  std::fputc('\n', fp);
  const size_t rows = table.cols.empty() ? 0 : table.cols[0].size();
  for (size_t i = 0; i < rows; ++i) {
    for (size_t k = 0; k < table.cols.size(); ++k) {
      const PetscReal v = table.cols[k][i];
      if (std::isnan(v)) std::fprintf(fp, "%snan", k ? "," : "");
      else std::fprintf(fp, "%s%.17g", k ? "," : "", (double)v);
    }
    std::fputc('\n', fp);
  }
  const bool ok = std::fflush(fp) == 0 && !std::ferror(fp);
  const bool closed = std::fclose(fp) == 0;
  if (!ok || !closed) std::remove(tmp.c_str());
  PetscCheck(ok && closed, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "Writing %s failed (disk full?)", tmp.c_str());
  PetscCheck(std::rename(tmp.c_str(), path.c_str()) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "Cannot rename %s to %s", tmp.c_str(), path.c_str());
  PetscFunctionReturn(0);
}

bool CsvPathWritable(const std::string &path) {
  const std::string probe = path + ".probe." + std::to_string((long)getpid());
  FILE *fp = std::fopen(probe.c_str(), "w");
  if (!fp) return false;
  std::fclose(fp);
  std::remove(probe.c_str());
  return true;
}

} // namespace csph
