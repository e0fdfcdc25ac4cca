#pragma once
/// @file live_book.hpp
/// @brief What the live display knows, kept from the DDS readers' threads: each aircraft's
/// latest state (and the one before, for its ground speed), its latest advisory, and the
/// service's status. The readers' handlers only copy in (STYLE 8); the feed's own thread
/// turns the book into a frame.
#include <chrono>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "adapters/display/display_frame.hpp"
#include "adapters/dds/messages.hpp"
#include "core/model_settings.hpp"

namespace tma::display {

class LiveBook {
 public:
  using Clock = std::chrono::steady_clock;
  /// `forget_after`: an aircraft with no state this long (wall) leaves the picture (a
  /// source that died without disposing of it); `horizon_steps`, `step_s`: dead reckoning
  /// of aircraft without an advisory.
  LiveBook(SeparationMinima minima, Clock::duration forget_after, int horizon_steps, double step_s);

  void on_state(dds::StateMessage&& s, Clock::time_point now);
  void on_state_disposed(const std::string& id);
  void on_advisory(dds::AdvisoryMessage&& a);
  void on_advisory_disposed(const std::string& id);
  void on_status(dds::StatusMessage&& s);

  /// True when a status came since the last frame() (the service finished an update).
  bool status_pending() const;
  /// True when a state came since the last frame().
  bool states_changed() const;
  /// True when an advisory of the last status's update, or a state of its picture time,
  /// came after that status's frame (states, advisories and status are separate topics,
  /// from two participants: their order is not kept): a frame now shows it.
  bool late_arrival() const;
  /// The picture now; takes the pending status (if any) into the frame. With a status,
  /// each aircraft at the status's picture time (the service's picture: those it had a
  /// state of by then, disposed or not since); without, each at its latest state.
  DisplayFrame frame(Clock::time_point now);

 private:
  /// An aircraft's latest states, oldest first: a status's frame shows each aircraft at the
  /// service's picture time, which the source may already have moved on from (its next
  /// state, or its disposal, can arrive before a late status).
  struct Tracked {
    std::deque<dds::StateMessage> states;
    Clock::time_point received;
    bool disposed = false;  ///< kept until a frame at its last state's time has been made
  };
  static constexpr std::size_t kStatesKept = 4;
  DisplayAircraft aircraft_view(const Tracked& t, std::size_t index) const;

  mutable std::mutex mutex_;
  SeparationMinima minima_;
  Clock::duration forget_after_;
  int horizon_steps_;
  double step_s_;
  std::map<std::string, Tracked> tracks_;
  std::map<std::string, dds::AdvisoryMessage> advisories_;
  std::optional<dds::StatusMessage> pending_status_;
  bool states_changed_ = false;
  bool late_ = false;
  bool status_framed_ = false;  ///< a frame has taken a status (last_update_, last_picture_s_ are its)
  double last_picture_s_ = 0;
  std::uint32_t updates_seen_ = 0;
  std::uint32_t deadlines_met_ = 0;
  std::uint32_t last_update_ = 0;
};

/// Advisory → the display's advice (controller terms as the service set them).
Advice advice_of(const dds::AdvisoryMessage& a);
/// Status → the display's status (rejected samples by reason, only those counted).
DisplayStatus status_of(const dds::StatusMessage& s);

} // namespace tma::display
