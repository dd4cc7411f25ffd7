#pragma once
// Move-only owner of one DDS entity handle: deleting the owner deletes the entity (and its children).
#include <dds/dds.h>

#include <utility>

namespace gpipm {

class DdsEntity {
 public:
  DdsEntity() = default;
  explicit DdsEntity(dds_entity_t handle) noexcept : handle_(handle) {}
  ~DdsEntity() { reset(); }
  DdsEntity(DdsEntity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  DdsEntity& operator=(DdsEntity&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  DdsEntity(const DdsEntity&) = delete;
  DdsEntity& operator=(const DdsEntity&) = delete;

  dds_entity_t get() const noexcept { return handle_; }
  explicit operator bool() const noexcept { return handle_ > 0; }
  void reset() noexcept {
    // Deleting may fail only when the domain is already gone (process teardown); nothing to do then.
    if (handle_ > 0) (void)dds_delete(handle_);
    handle_ = 0;
  }

 private:
  dds_entity_t handle_ = 0;
};

// Samples loaned by dds_take/dds_read, returned to the reader however the scope is left.
class DdsLoan {
 public:
  DdsLoan(dds_entity_t reader, void** samples, dds_return_t count) : reader_(reader), samples_(samples), n_(count) {}
  ~DdsLoan() {
    if (n_ > 0) (void)dds_return_loan(reader_, samples_, n_);
  }
  DdsLoan(const DdsLoan&) = delete;
  DdsLoan& operator=(const DdsLoan&) = delete;

 private:
  dds_entity_t reader_;
  void** samples_;
  dds_return_t n_;
};

}  // namespace gpipm
