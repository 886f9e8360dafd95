#include "emusim/foundation/FileOutput.h"

#include "emusim/foundation/Error.h"

#include <cstdio>
#include <fstream>

namespace emusim {

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string partial = path + ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot open for writing");
    out << text;
    out.flush();
    if (!out) {
      std::remove(partial.c_str());
      throw Error(path + ": write failed");
    }
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    std::remove(partial.c_str());
    throw Error(path + ": cannot rename the completed file into place");
  }
}

}  // namespace emusim
