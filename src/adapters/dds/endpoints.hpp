#pragma once
/// @file endpoints.hpp
/// @brief Typed RAII roles on a Domain, in core terms: a Writer<M> publishes messages M
/// (converted to IDL, bounds checked first), a Reader<M> delivers them from its own WaitSet
/// thread. M is one of StateMessage, FrameMessage, AdvisoryMessage, StatusMessage.
///
/// QoS comes from a named profile of the domain's XML file; the Deadline period is set here
/// because it depends on the update interval and the clock rate (SPEC "accelerated clocks":
/// scaled by 1/K), which XML cannot express.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "domain.hpp"
#include "messages.hpp"

namespace tma::dds {

struct EndpointQos {
  std::string profile;               ///< data_writer / data_reader profile name in the QoS file
  std::optional<double> deadline_s;  ///< per-instance Deadline period; empty keeps the profile's
  /// Readers of keyed topics: recreate the data reader (VOLATILE) when samples of half its
  /// max_instances were taken (the other half is headroom for samples not yet taken, which
  /// count too) or it refuses a sample for its instance limit. Fast DDS 2.9 has no limit of
  /// instances per writer on a reader and never frees the instance of a live writer that
  /// does not unregister it, so one writer that floods new keys would fill the reader for
  /// good and every new real aircraft would be refused. A recreated reader starts empty
  /// (the flood's history is not sent again to a VOLATILE reader). Make before break: the
  /// old reader is still taken from until the new one has matched its writers (discovery
  /// took over a second under a flood), so no source falls silent meanwhile.
  bool recycle_when_full = false;
  /// Also hear writers whose QoS this reader's profile cannot match (issue 17: a source with
  /// a vendor's default QoS is heard, with a warning, rather than ignored): a second reader,
  /// created when the first such writer is reported, asks for VOLATILE, an AUTOMATIC
  /// liveliness of infinite lease and no Deadline, and is otherwise the same (RELIABLE,
  /// XCDR1, its limits, recycle_when_full).
  /// It matches every writer the strict reader does too, so a sample taken from it is
  /// delivered only when its writer is one the strict reader cannot match (by what discovery
  /// said the writer offers), through the same on_sample/on_disposed; on_lenient_writer says
  /// so once per such writer.
  bool lenient = false;
};

/// Result of a write: false with the reason when the message exceeds the IDL bounds or
/// Fast DDS refused it.
struct WriteResult {
  bool ok = true;
  std::string error;
};

/// Readers a writer cannot serve because they request more than it offers (so none of its
/// samples reach them): the total since the writer was created, and the policy that failed
/// last (e.g. "DEADLINE").
struct IncompatibleQos {
  std::uint32_t total = 0;
  std::string last_policy;
};

template <class Message>
class Writer {
 public:
  /// Creates a publisher and a data writer on `topic`; throws std::runtime_error naming the
  /// profile or topic on failure.
  Writer(Domain& domain, const std::string& topic, const EndpointQos& qos);
  /// Deletes the data writer and its publisher.
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  WriteResult write(const Message& m);
  /// Tells readers that the instance with this id is gone (keyed messages: state, advisory),
  /// and frees it in the writer.
  WriteResult dispose(const std::string& id);

  int matched_readers() const;
  /// Waits until at least `count` readers are matched; false on timeout.
  bool wait_for_readers(int count, std::chrono::milliseconds timeout) const;
  /// Readers discovered whose requested QoS this writer cannot offer (polled: a source
  /// checks it each step and says so when it grows).
  IncompatibleQos offered_incompatible_qos() const;
  /// Waits until every matched reliable reader has acknowledged every sample written so far
  /// (a source that must not lose a sample to KEEP_LAST replacement, or that exits after its
  /// last write); false on timeout.
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) const;
  /// How long flush_last_samples waits: long enough for loopback, short enough that a
  /// subscriber that vanished does not hold a source's exit up.
  static constexpr std::chrono::milliseconds kLastSamplesWait{2000};
  /// What a source calls after its last writes (the disposals before it exits: a writer
  /// deleted with samples unacknowledged drops them): wait_for_acknowledgments for at most
  /// kLastSamplesWait; false on timeout.
  bool flush_last_samples() const { return wait_for_acknowledgments(kLastSamplesWait); }
  /// The data representations this writer's QoS declares ("XCDR1", "XCDR2", "XML"), as
  /// Fast DDS holds them.
  std::vector<std::string> data_representations() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What a Reader reports, each from the reader's WaitSet thread: handlers must only copy
/// what they get into their owner's structures (no solver work, no blocking).
template <class Message>
struct ReaderHandlers {
  std::function<void(Message&&)> on_sample;
  std::function<void(const std::string& id)> on_disposed;         ///< keyed messages
  std::function<void(int alive_writers)> on_liveliness;          ///< a writer appeared or died
  std::function<void(const std::string& id)> on_deadline_missed;  ///< per instance; id empty if unkeyed
  std::function<void(int matched_writers)> on_matched;
  /// Samples Fast DDS refused (resource limits) or reported lost: totals since the reader
  /// was created (over its recreations), and what happened last.
  std::function<void(std::uint32_t refused_total, std::uint32_t lost_total, const std::string& what)> on_refused;
  /// A writer was discovered whose offered QoS cannot satisfy what this reader requests (so
  /// it never matches and none of its samples arrive): the total since the reader was
  /// created, one per such writer, and the policy that failed last (e.g. "DURABILITY").
  std::function<void(std::uint32_t incompatible_total, const std::string& policy)> on_incompatible_qos;
  /// EndpointQos::lenient: the first sample of a writer that only the lenient reader hears:
  /// its GUID in hex (as StateMessage::writer), how many such writers there have been, and
  /// what it offers against what the profile asks, one clause per policy ("offered VOLATILE,
  /// asks TRANSIENT_LOCAL for late-joiner state; ...").
  std::function<void(const std::string& writer, std::uint32_t lenient_total, const std::string& mismatch)>
      on_lenient_writer;
};

template <class Message>
class Reader {
 public:
  /// Creates a subscriber and a data reader on `topic` and starts the WaitSet thread;
  /// throws std::runtime_error naming the profile or topic on failure.
  Reader(Domain& domain, const std::string& topic, const EndpointQos& qos, ReaderHandlers<Message> handlers);
  /// Stops the thread through a guard condition, then deletes the reader and its subscriber.
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  int matched_writers() const;
  /// Waits until at least `count` writers are matched; false on timeout.
  bool wait_for_writers(int count, std::chrono::milliseconds timeout) const;
  /// The data representations this reader's QoS accepts, as Writer::data_representations.
  std::vector<std::string> data_representations() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace tma::dds
