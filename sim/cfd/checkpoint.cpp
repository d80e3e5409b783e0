#include "sim/cfd/checkpoint.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

#include "core/atomic_output.h"
#include "core/input_error.h"

namespace hoverlab::cfd {
namespace {

constexpr char kMagic[] = "hoverlab cfd checkpoint 2\n";
constexpr char kMagicWithoutMotion[] = "hoverlab cfd checkpoint 1\n";  // same length
static_assert(sizeof kMagic == sizeof kMagicWithoutMotion);

template <typename T>
void Put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

class Reader {
 public:
  Reader(std::string bytes, std::string path) : bytes_(std::move(bytes)), path_(std::move(path)) {}
  template <typename T>
  T Get() {
    T value;
    Need(sizeof value);
    std::memcpy(&value, bytes_.data() + at_, sizeof value);
    at_ += sizeof value;
    return value;
  }
  void Array(std::vector<double>& values) {
    const auto count = Get<std::uint64_t>();
    if (count != values.size()) throw InputError::In(path_, "checkpoint array size does not match the grid");
    Need(count * sizeof(double));
    std::memcpy(values.data(), bytes_.data() + at_, count * sizeof(double));
    at_ += count * sizeof(double);
  }
  // A record of any length (its count is checked against the bytes left before anything is allocated).
  std::vector<double> Record() {
    const auto count = Get<std::uint64_t>();
    if (count > (bytes_.size() - at_) / sizeof(double)) throw InputError::In(path_, "checkpoint is truncated");
    std::vector<double> values(count);
    if (count > 0) std::memcpy(values.data(), bytes_.data() + at_, count * sizeof(double));  // data() may be null
    at_ += count * sizeof(double);
    return values;
  }
  bool AtEnd() const { return at_ == bytes_.size(); }

 private:
  void Need(std::size_t n) const {
    if (at_ + n > bytes_.size()) throw InputError::In(path_, "checkpoint is truncated");
  }
  std::string bytes_, path_;
  std::size_t at_ = sizeof kMagic - 1;
};

}  // namespace

std::string CheckpointBytes(const Grid& grid, double dt_s, const FlowState& state, const std::vector<double>& motion) {
  std::string out(kMagic);
  for (int d = 0; d < 3; ++d) Put(out, static_cast<std::int32_t>(grid.n(d)));
  Put(out, static_cast<std::int64_t>(state.step));
  Put(out, static_cast<std::uint8_t>(state.has_history));
  Put(out, dt_s);
  auto put_array = [&](const Array3& a) {
    Put(out, static_cast<std::uint64_t>(a.values().size()));
    out.append(reinterpret_cast<const char*>(a.data()), a.values().size() * sizeof(double));
  };
  for (int d = 0; d < 3; ++d) put_array(state.vel[d]);
  put_array(state.phi);
  for (int d = 0; d < 3; ++d) put_array(state.explicit_prev[d]);
  Put(out, static_cast<std::uint64_t>(motion.size()));
  if (!motion.empty()) out.append(reinterpret_cast<const char*>(motion.data()), motion.size() * sizeof(double));
  return out;
}

void WriteCheckpoint(const std::string& path, const Grid& grid, double dt_s, const FlowState& state,
                     const std::vector<double>& motion) {
  WriteFileAtomically(path, CheckpointBytes(grid, dt_s, state, motion));
}

FlowState ReadCheckpoint(const std::string& path, const Grid& grid, double dt_s) {
  Checkpoint c = ReadCheckpointWithMotion(path, grid, dt_s);
  if (!c.motion.empty())
    throw InputError::In(path, "checkpoint of a case with a moving moth: restart it with that case");
  return std::move(c.state);
}

Checkpoint ReadCheckpointWithMotion(const std::string& path, const Grid& grid, double dt_s) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError::In(path, "cannot open checkpoint for reading");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const bool with_motion = bytes.compare(0, sizeof kMagic - 1, kMagic) == 0;
  if (!with_motion && bytes.compare(0, sizeof kMagicWithoutMotion - 1, kMagicWithoutMotion) != 0)
    throw InputError::In(path, "not a hoverlab cfd checkpoint");
  Reader r(std::move(bytes), path);
  for (int d = 0; d < 3; ++d)
    if (r.Get<std::int32_t>() != grid.n(d))
      throw InputError::In(path, "checkpoint grid size differs from the case's grid");
  FlowState state = MakeFlowState(grid);
  state.step = static_cast<long>(r.Get<std::int64_t>());
  state.has_history = r.Get<std::uint8_t>() != 0;
  if (r.Get<double>() != dt_s) throw InputError::In(path, "checkpoint time step differs from the case's time.dt_s");
  for (int d = 0; d < 3; ++d) r.Array(state.vel[d].values());
  r.Array(state.phi.values());
  for (int d = 0; d < 3; ++d) r.Array(state.explicit_prev[d].values());
  Checkpoint out{std::move(state), {}};
  if (with_motion) out.motion = r.Record();
  if (!r.AtEnd()) throw InputError::In(path, "checkpoint has trailing bytes");
  return out;
}

}  // namespace hoverlab::cfd
