#pragma once
/// @file landing_sequence.hpp
/// @brief Runway management for arrivals (issue 18 item 4; the report's "future work": an
/// outside observer with priorities): a landing sequence with target threshold times at
/// least the wake turbulence separation apart, kept from update to update, with priority
/// for low-fuel and emergency aircraft.
///
/// Each update every arrival gets an estimated time at the threshold (its distance to go
/// along the path it flies without traffic, at the approach speeds) and a place in the
/// sequence. The order is the last update's, new aircraft placed by their estimate; an
/// aircraft passes the one ahead when it has a higher priority, or (same priority) an
/// earlier key: the estimate it joined with, moved earlier when its estimate is earlier by
/// more than a margin and later when it can no longer make its slot (a missed approach), so
/// one flying a stretched path keeps its place. Never past one that is committed (on the
/// final approach course, or due within the freeze time); and one on the final approach
/// course passes one due after it that is not (it cannot wait). Each target time is the later of the aircraft's estimate and
/// the one ahead's target plus the spacing: the larger of the radar minimum and the wake
/// turbulence distance by their categories (wake_category.hpp), times a buffer, at the
/// follower's approach speed, and at least the runway occupancy time.
///
/// The planner absorbs a delay by path stretching (path_stretch.hpp): the arrival's join
/// point moves out along the extended centreline until its path is as long as it can fly in
/// the time it has, as a controller extends a downwind leg to fit a landing slot.
#include <map>
#include <string>
#include <vector>

#include "constants.hpp"
#include "wake_category.hpp"

namespace tma {

struct SequencingSettings {
  bool enabled = false;
  real radar_minimum_m = 5556.0f;     ///< 3 NM on final
  real spacing_buffer = 1.15f;        ///< on the distance: compression on final, the wind
  real runway_occupancy_s = 60.0f;    ///< at least this between two landings
  real freeze_s = 240.0f;             ///< due within this: the order up to it is fixed
  real resequence_margin_s = 30.0f;   ///< an estimate earlier by more than this moves it up
  real missed_slot_s = 120.0f;        ///< an estimate later than its target by more: placed anew
  /// Fuel left below this many minutes of holding (level at the approach entry speed, 1,500
  /// ft, clean) is low fuel: the aircraft goes ahead of those with more.
  real low_fuel_reserve_min = 30.0f;
};

/// Higher goes first; an aircraft never passes one of higher priority.
enum class SequencePriority : int { None = 0, LowFuel = 1, Emergency = 2 };

const char* sequence_priority_name(SequencePriority p);

struct SequenceCandidate {
  std::string id;
  real eta_s = 0;                 ///< estimated time at the threshold, unconstrained
  WakeCategory wake = WakeCategory::Medium;
  SequencePriority priority = SequencePriority::None;
  real approach_tas_mps = 70.0f;  ///< its speed over the threshold: the spacing's distance to time
  bool committed = false;         ///< on the final approach course: nobody passes it
};

struct SequenceSlot {
  std::string id;
  int number = 0;      ///< 1: the next to land
  real eta_s = 0;      ///< as the candidate's
  real target_s = 0;   ///< target threshold time
  SequencePriority priority = SequencePriority::None;
  WakeCategory wake = WakeCategory::Medium;
};

/// Time to fly `distance_m` along the approach: the part beyond the gate at `far_tas_mps`,
/// the last `gate_m` at `gate_tas_mps`; and its inverse (the distance flown in `time_s`).
real approach_time_s(real distance_m, real gate_m, real far_tas_mps, real gate_tas_mps);
real approach_distance_m(real time_s, real gate_m, real far_tas_mps, real gate_tas_mps);

/// The spacing at the threshold behind `leader`, in seconds, for `follower`.
real threshold_spacing_s(const SequencingSettings& s, const SequenceCandidate& leader,
                         const SequenceCandidate& follower);

class LandingSequencer {
 public:
  explicit LandingSequencer(SequencingSettings settings) : settings_(settings) {}

  /// The sequence of `arrivals` at time `now_s`, first to land first. Aircraft no longer
  /// among them are forgotten.
  std::vector<SequenceSlot> update(const std::vector<SequenceCandidate>& arrivals, real now_s);
  void clear() {
    order_.clear();
    entries_.clear();
  }
  const SequencingSettings& settings() const { return settings_; }

 private:
  SequencingSettings settings_;
  /// What the sequence keeps of an aircraft: the estimate that places it, its last target.
  struct Entry {
    real key_s = 0;
    real target_s = 0;
  };
  std::vector<std::string> order_;  ///< the last update's sequence
  std::map<std::string, Entry> entries_;
};

}  // namespace tma
