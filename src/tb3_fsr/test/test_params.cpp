// The parameter readers of common/params.h on a scripted source: fallbacks, ranges, wrong types and the
// struct check, each message naming the resolved parameter (what a node's FATAL and a profile's error say).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <variant>

#include "tb3_fsr/common/params.h"

namespace tb3_fsr {
namespace {

// Values by name; a value of another type than asked for is "set with the wrong type".
class MapParams final : public ParamSource {
 public:
  using Value = std::variant<std::string, bool, int, double>;
  explicit MapParams(std::map<std::string, Value> values) : values_(std::move(values)) {}

  bool get(const std::string& name, std::string& value) const override { return read(name, value, "a string"); }
  bool get(const std::string& name, bool& value) const override { return read(name, value, "true or false"); }
  bool get(const std::string& name, int& value) const override { return read(name, value, "an integer"); }
  bool get(const std::string& name, double& value) const override {
    const auto it = values_.find(name);
    if (it != values_.end() && std::holds_alternative<int>(it->second)) {
      value = std::get<int>(it->second);  // as a node reads an integer into a double
      return true;
    }
    return read(name, value, "a number");
  }
  bool get(const std::string& name, std::vector<std::string>&) const override {
    if (values_.count(name) != 0) throw ParamError(resolve(name) + " must be a list of strings");
    return false;
  }
  std::string resolve(const std::string& name) const override { return "/node/" + name; }
  std::string scope() const override { return "/node"; }

 private:
  template <typename T>
  bool read(const std::string& name, T& value, const char* type) const {
    const auto it = values_.find(name);
    if (it == values_.end()) return false;
    if (!std::holds_alternative<T>(it->second)) throw ParamError(resolve(name) + " must be " + type);
    value = std::get<T>(it->second);
    return true;
  }
  std::map<std::string, Value> values_;
};

std::string errorOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const ParamError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Params, SetValuesWinOverTheFallback) {
  const MapParams src({{"rate", 20}, {"name", std::string("x")}, {"on", true}, {"robot/max_linear", 0.2}});
  EXPECT_DOUBLE_EQ(positiveParam(src, "rate", 10.0), 20.0);
  EXPECT_DOUBLE_EQ(positiveParam(src, "unset", 10.0), 10.0);
  EXPECT_EQ(stringParam(src, "name", "y"), "x");
  EXPECT_TRUE(boolParam(src, "on", false));
  EXPECT_EQ(positiveIntParam(src, "rate", 1), 20);
  EXPECT_DOUBLE_EQ(loadVelocityLimits(src, "robot").max_linear, 0.2);
  EXPECT_DOUBLE_EQ(loadVelocityLimits(src, "robot").max_angular, VelocityLimits{}.max_angular);
}

TEST(Params, BadValuesNameTheParameter) {
  const MapParams src({{"rate", -1.0}, {"count", 0}, {"seed", -3}, {"fast", std::string("yes")},
                       {"gap", -0.5}, {"nan", std::nan("")}});
  EXPECT_EQ(errorOf([&] { positiveParam(src, "rate", 1.0); }), "/node/rate must be a number > 0 (got -1)");
  EXPECT_EQ(errorOf([&] { positiveIntParam(src, "count", 1); }), "/node/count must be an integer >= 1 (got 0)");
  EXPECT_EQ(errorOf([&] { seedParam(src, "seed", 1); }), "/node/seed must be an integer >= 0 (got -3)");
  EXPECT_EQ(errorOf([&] { nonNegativeParam(src, "gap", 0.0); }), "/node/gap must be a number >= 0 (got -0.5)");
  EXPECT_EQ(errorOf([&] { finiteParam(src, "nan", 0.0); }), "/node/nan must be a finite number (got nan)");
  EXPECT_EQ(errorOf([&] { positiveParam(src, "fast", 1.0); }), "/node/fast must be a number");
  EXPECT_EQ(errorOf([&] { positiveIntParam(src, "rate", 1); }), "/node/rate must be an integer");
  EXPECT_EQ(errorOf([&] { requireValid(src, "k1 must be > 0"); }), "/node: k1 must be > 0");
  EXPECT_EQ(errorOf([&] { requireValid(src, ""); }), "no error");
}

}  // namespace
}  // namespace tb3_fsr
