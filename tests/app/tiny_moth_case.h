// The tiny free moth of tests/data (24³ cells, 80 steps per wingbeat; plumbing, not physics) for
// the command-line tests.
#pragma once

#include <string>

#include "tests/support/temp_dir.h"

namespace hoverlab::testing {

// Its text, with the model's path made absolute so that the case can be rewritten into a
// temporary folder.
inline std::string TinyMothCase() {
  std::string text = ReadText(HOVERLAB_DATA_DIR "/../tests/data/moth_tiny_case.json");
  const std::string relative = "\"../../data/moth/manduca_trimmed.json\"";
  const std::size_t at = text.find(relative);
  if (at != std::string::npos) text.replace(at, relative.size(), "\"" HOVERLAB_DATA_DIR "/moth/manduca_trimmed.json\"");
  return text;
}

}  // namespace hoverlab::testing
