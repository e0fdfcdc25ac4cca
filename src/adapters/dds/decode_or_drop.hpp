#pragma once
/// @file decode_or_drop.hpp
/// @brief The generated type support of a topic, with samples that do not decode dropped
/// instead of ending the process.
///
/// Why. fastddsgen 2.3's deserialize catches only Fast CDR's NotEnoughMemoryException; any
/// other (a payload whose encapsulation header is not CDR's, BadParamException) leaves it,
/// passes through DataReader::take into the reader's thread and terminates the process:
/// one malformed sample from any participant on the domain stopped tma-advisord (found by
/// scripts/fuzz.sh's state_sample target; test DdsEndpoints.ASampleThatIsNotCdr...). With
/// this wrapper deserialize returns false for it, and the sample is left default (Fast DDS
/// 2.9 still hands it to take as valid data, in a loaned buffer that may hold an earlier
/// sample: left as it was, it would pass for that one): its empty id is then rejected and
/// counted as malformed by the service (sample_validation.cpp), and the reader goes on.
#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

namespace tma::dds {

template <class Generated>
class DecodeOrDrop : public Generated {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return Generated::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      *static_cast<typename Generated::type*>(data) = typename Generated::type{};
      return false;
    }
  }
};

} // namespace tma::dds
