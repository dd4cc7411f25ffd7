#pragma once
// One sample as DDS delivered it, held by reference from the take to the write: its bytes are never copied
// on the way. (Copying every sample into a vector of its own made the recorder allocate each payload twice,
// in two threads' heaps.)
#include <dds/ddsi/ddsi_serdata.h>

#include <cstddef>
#include <cstdint>
#include <utility>

namespace gpipm::bag::detail {

class SerializedSample {
 public:
  SerializedSample() = default;
  explicit SerializedSample(const ddsi_serdata* d) : d_(ddsi_serdata_ref(d)), size_(ddsi_serdata_size(d)) {}
  ~SerializedSample() { reset(); }
  SerializedSample(SerializedSample&& other) noexcept
      : d_(std::exchange(other.d_, nullptr)), size_(std::exchange(other.size_, 0)) {}
  SerializedSample& operator=(SerializedSample&& other) noexcept {
    if (this != &other) {
      reset();
      d_ = std::exchange(other.d_, nullptr);
      size_ = std::exchange(other.size_, 0);
    }
    return *this;
  }
  SerializedSample(const SerializedSample&) = delete;
  SerializedSample& operator=(const SerializedSample&) = delete;

  std::size_t size() const { return size_; }

  // Calls use(data, size) with the sample's bytes, contiguous: Cyclone's default serdata, which the recorder's
  // typed readers receive, keeps its header and data in one block.
  template <class Use>
  void with_bytes(Use&& use) const {
    if (d_ == nullptr || size_ == 0) {
      use(static_cast<const std::uint8_t*>(nullptr), std::size_t{0});
      return;
    }
    ddsrt_iovec_t iov{};
    ddsi_serdata* ref = ddsi_serdata_to_ser_ref(d_, 0, size_, &iov);
    // Released however `use` ends (it may throw: a full disk).
    struct Release {
      ddsi_serdata* ref;
      const ddsrt_iovec_t* iov;
      ~Release() { ddsi_serdata_to_ser_unref(ref, iov); }
    } release{ref, &iov};
    use(static_cast<const std::uint8_t*>(iov.iov_base), static_cast<std::size_t>(iov.iov_len));
  }

 private:
  void reset() {
    if (d_ != nullptr) ddsi_serdata_unref(d_);
    d_ = nullptr;
    size_ = 0;
  }

  ddsi_serdata* d_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace gpipm::bag::detail
