// An error in an input file (map, world, ...) that names the file and, where there is one, the field.
#pragma once

#include <stdexcept>
#include <string>

namespace tb3_fsr {

class FileError : public std::runtime_error {
 public:
  // what() reads "FILE: <field_kind> 'FIELD': WHAT", or "FILE: WHAT" without a field.
  FileError(const std::string& file, const std::string& field, const std::string& what,
            const std::string& field_kind = "field");
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  std::string field_;
};

}  // namespace tb3_fsr
