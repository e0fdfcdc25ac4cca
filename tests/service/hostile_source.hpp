#pragma once
/// @file hostile_source.hpp
/// @brief A third-party participant publishing AircraftState beside the real source (issue
/// 22): `writers` DDS writers (each a source to the service) with no resource limits
/// (config/service/test/hostile_qos.xml), and a thread that writes what a schedule says.
///
/// The participant lives on its own thread at a low CPU priority (nice 10; the
/// threads Fast DDS starts for it inherit that): a hostile source sits on another host, not
/// on the service's cores. Here it shares two cores with the service, the plant and the
/// solver, and without this its own serialisation and sending took CPU time from them that
/// no service could defend (aircraft went silent for over a second on a loaded machine).
/// What the service must take is unchanged: the schedule writes the same samples.
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <future>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "adapters/dds/endpoints.hpp"
#include "harness.hpp"

namespace tma::testing {

class HostileSource {
 public:
  /// Called every millisecond with the milliseconds since the start; writes through `write`.
  using Schedule = std::function<void(int ms, const std::function<void(int writer, const dds::StateMessage&)>& write)>;

  HostileSource(int domain, int writers, Schedule schedule) {
    std::promise<void> created;
    ready_ = created.get_future();
    thread_ = std::thread([this, domain, writers, schedule, created = std::move(created)]() mutable {
      // This thread only (Linux nice values are per thread); failure leaves it at the default.
      (void)setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
      try {
        create(domain, writers);
        created.set_value();
      } catch (...) {
        created.set_exception(std::current_exception());
        return;
      }
      const auto start = std::chrono::steady_clock::now();
      const auto write = [this](int w, const dds::StateMessage& m) {
        if (writers_[static_cast<std::size_t>(w)]->write(m).ok) ++written_;
      };
      for (int ms = 0; !stop_; ++ms) {
        schedule(ms, write);
        std::this_thread::sleep_until(start + std::chrono::milliseconds(ms + 1));
      }
      writers_.clear();
      domain_.reset();
    });
    ready_.wait();
  }
  ~HostileSource() {
    stop_ = true;
    thread_.join();
  }
  /// Whether every writer has matched the service's reader within `timeout`; rethrows what
  /// creating the participant threw.
  bool wait_for_service(std::chrono::milliseconds timeout) {
    ready_.get();
    for (auto& w : writers_) {
      if (!w->wait_for_readers(1, timeout)) return false;
    }
    return true;
  }
  std::uint64_t written() const { return written_; }

 private:
  void create(int domain, int writers) {
    dds::DomainSettings s;
    s.domain_id = domain;
    s.qos_file = source_path("config/service/test/hostile_qos.xml");
    s.participant_profile = "tma_hostile_participant";
    s.participant_name = "hostile";
    domain_ = std::make_unique<dds::Domain>(s);
    for (int i = 0; i < writers; ++i) {
      // The Deadline the service's reader asks for (1.5 intervals) must be offered.
      writers_.push_back(std::make_unique<dds::Writer<dds::StateMessage>>(
          *domain_, "tma/aircraft_states", dds::EndpointQos{"tma_hostile_states_writer", 0.5}));
    }
  }

  std::unique_ptr<dds::Domain> domain_;
  std::vector<std::unique_ptr<dds::Writer<dds::StateMessage>>> writers_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> written_{0};
  std::shared_future<void> ready_;
  std::thread thread_;
};

}  // namespace tma::testing
