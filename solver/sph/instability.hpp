#pragma once
// A run that goes unstable stops with this error: where (particle), when (time, step), what.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace mesosph::sph {

class InstabilityError : public std::runtime_error {
 public:
  InstabilityError(double time, std::uint64_t step, std::int64_t particle, std::string quantity,
                   std::string detail)
      : std::runtime_error(format(time, step, particle, quantity, detail)),
        time_(time),
        step_(step),
        particle_(particle),
        quantity_(std::move(quantity)) {}
  double time() const { return time_; }
  std::uint64_t step() const { return step_; }
  std::int64_t particle() const { return particle_; }
  const std::string& quantity() const { return quantity_; }

 private:
  static std::string format(double time, std::uint64_t step, std::int64_t particle,
                            const std::string& quantity, const std::string& detail) {
    std::string s = "run went unstable at t = " + std::to_string(time) + " s (step " +
                    std::to_string(step) + "): " + quantity;
    if (particle >= 0) s += " of particle " + std::to_string(particle);
    if (!detail.empty()) s += ": " + detail;
    return s;
  }
  double time_;
  std::uint64_t step_;
  std::int64_t particle_;
  std::string quantity_;
};

}  // namespace mesosph::sph
