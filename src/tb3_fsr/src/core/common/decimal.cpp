#include "tb3_fsr/common/decimal.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace tb3_fsr {

std::string parseDecimal(const std::string& text, double& value) {
  const auto digits = [&text](size_t& i) {
    const size_t from = i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    return i - from;
  };
  size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  size_t mantissa = digits(i);
  if (i < text.size() && text[i] == '.') ++i, mantissa += digits(i);
  bool ok = mantissa > 0;
  if (ok && i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    ok = digits(i) > 0;
  }
  if (!ok || i != text.size()) return "not a decimal number: '" + text + "'";
  errno = 0;
  value = std::strtod(text.c_str(), nullptr);
  if (errno == ERANGE && std::abs(value) > 1.0) return "out of range: '" + text + "'";
  return "";
}

}  // namespace tb3_fsr
