// Scene files in options/: where they are and which exist (-scene NAME, -scene_list).
// References: docs/scenes.md.
#include "scene/scene_files.hpp"
#include <algorithm>
#include <cstdlib>
#include <dirent.h>

namespace csph {

std::string SceneOptionsDir() {
  const char *env = std::getenv("CSPH_OPTIONS_DIR");
  return env && *env ? env : CSPH_SOURCE_DIR "/options";
}

std::vector<std::string> SceneNames() {
  std::vector<std::string> names;
  if (DIR *d = opendir(SceneOptionsDir().c_str())) {
    while (dirent *e = readdir(d)) {
      const std::string f = e->d_name;
      if (f.size() > 5 && f.compare(f.size() - 5, 5, ".opts") == 0) names.push_back(f.substr(0, f.size() - 5));
    }
    closedir(d);
  }
  std::sort(names.begin(), names.end());
  return names;
}

} // namespace csph
