#include "tb3_fsr/common/file_error.h"

namespace tb3_fsr {

FileError::FileError(const std::string& file, const std::string& field, const std::string& what,
                     const std::string& field_kind)
    : std::runtime_error(file + (field.empty() ? "" : ": " + field_kind + " '" + field + "'") + ": " + what),
      file_(file),
      field_(field) {}

}  // namespace tb3_fsr
