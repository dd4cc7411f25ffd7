#include "gpipm/raw_cdr_type.hpp"

#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>
#include <dds/ddsi/q_radmin.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>

namespace gpipm {
namespace {

// `c` first, so Cyclone's pointer to the ddsi_serdata is a pointer to the whole object.
struct RawSerdata {
  ddsi_serdata c;
  std::size_t size;
  unsigned char* bytes;  // size rounded up to 4 (the protocol sends whole words), padding zeroed
  // Where `bytes` lives when it is not a block of its own: a pooled block (bytes a few bytes into it).
  CdrBufferPool::Block block;
  std::shared_ptr<CdrBufferPool> pool;
};

struct RawSertype {
  ddsi_sertype c;
};

// What a dds_write of this type would take; unused by the player (it writes serdata) but kept valid.
struct RawSample {
  const void* data;
  std::size_t size;
};

// The protocol sends whole 4-byte words.
std::size_t padded_size(std::size_t size) { return (size + 3) & ~std::size_t{3}; }

RawSerdata* new_serdata(const ddsi_sertype* type, ddsi_serdata_kind kind, std::size_t size) {
  auto* d = new (std::nothrow) RawSerdata{};
  if (!d) return nullptr;
  const std::size_t padded = padded_size(size);
  // Not calloc: from_ser_iov writes every byte (a received cloud is megabytes; zeroing it first is a wasted pass).
  d->bytes = padded ? static_cast<unsigned char*>(std::malloc(padded)) : nullptr;
  if (padded && !d->bytes) {
    delete d;
    return nullptr;
  }
  d->size = size;
  ddsi_serdata_init(&d->c, type, kind);
  d->c.hash = type->serdata_basehash;  // keyless: one instance, one hash
  return d;
}

RawSerdata* raw(const ddsi_serdata* d) { return reinterpret_cast<RawSerdata*>(const_cast<ddsi_serdata*>(d)); }

bool eqkey(const ddsi_serdata*, const ddsi_serdata*) { return true; }
uint32_t get_size(const ddsi_serdata* d) { return static_cast<uint32_t>(raw(d)->size); }

// A received sample: its fragments, in order, possibly overlapping, copied into one block.
ddsi_serdata* from_ser(const ddsi_sertype* type, ddsi_serdata_kind kind, const struct nn_rdata* fragchain, size_t size) {
  RawSerdata* d = new_serdata(type, kind, size);
  if (!d) return nullptr;
  std::size_t off = 0;
  for (const nn_rdata* f = fragchain; f != nullptr && off < size; f = f->nextfrag) {
    if (f->maxp1 <= off) continue;  // adds nothing new
    const unsigned char* payload = NN_RMSG_PAYLOADOFF(f->rmsg, NN_RDATA_PAYLOAD_OFF(f));
    const std::size_t end = f->maxp1 < size ? f->maxp1 : size;
    std::memcpy(d->bytes + off, payload + (off - f->min), end - off);
    off = end;
  }
  const std::size_t padded = padded_size(size);
  if (padded > off) std::memset(d->bytes + off, 0, padded - off);
  return &d->c;
}

ddsi_serdata* from_ser_iov(const ddsi_sertype* type, ddsi_serdata_kind kind, ddsrt_msg_iovlen_t niov,
                           const ddsrt_iovec_t* iov, size_t size) {
  RawSerdata* d = new_serdata(type, kind, size);
  if (!d) return nullptr;
  std::size_t off = 0;
  for (ddsrt_msg_iovlen_t i = 0; i < niov && off < size; ++i) {
    const std::size_t n = iov[i].iov_len < size - off ? iov[i].iov_len : size - off;
    std::memcpy(d->bytes + off, iov[i].iov_base, n);
    off += n;
  }
  const std::size_t padded = padded_size(size);
  if (padded > off) std::memset(d->bytes + off, 0, padded - off);  // what the pieces did not cover, and the padding
  return &d->c;
}

ddsi_serdata* from_keyhash(const ddsi_sertype* type, const ddsi_keyhash*) {
  RawSerdata* d = new_serdata(type, SDK_KEY, 0);
  return d ? &d->c : nullptr;
}

ddsi_serdata* from_sample(const ddsi_sertype* type, ddsi_serdata_kind kind, const void* sample) {
  const auto* s = static_cast<const RawSample*>(sample);
  if (kind != SDK_DATA) return from_keyhash(type, nullptr);
  ddsrt_iovec_t iov{const_cast<void*>(s->data), static_cast<ddsrt_iov_len_t>(s->size)};
  return from_ser_iov(type, kind, 1, &iov, s->size);
}

void to_ser(const ddsi_serdata* d, size_t off, size_t sz, void* buf) { std::memcpy(buf, raw(d)->bytes + off, sz); }

ddsi_serdata* to_ser_ref(const ddsi_serdata* d, size_t off, size_t sz, ddsrt_iovec_t* ref) {
  ref->iov_base = raw(d)->bytes + off;
  ref->iov_len = static_cast<ddsrt_iov_len_t>(sz);
  return ddsi_serdata_ref(d);
}

void to_ser_unref(ddsi_serdata* d, const ddsrt_iovec_t*) { ddsi_serdata_unref(d); }

bool to_sample(const ddsi_serdata* d, void* sample, void**, void*) {
  auto* s = static_cast<RawSample*>(sample);
  s->data = raw(d)->bytes;
  s->size = raw(d)->size;
  return true;
}

// The instance map keeps the untyped form for as long as the writer lives: a key-only copy, so it
// does not pin a 5 MB cloud.
ddsi_serdata* to_untyped(const ddsi_serdata* d) {
  RawSerdata* u = new_serdata(d->type, SDK_KEY, 0);
  if (!u) return nullptr;
  u->c.type = nullptr;
  return &u->c;
}

bool untyped_to_sample(const ddsi_sertype*, const ddsi_serdata*, void* sample, void**, void*) {
  auto* s = static_cast<RawSample*>(sample);
  s->data = nullptr;
  s->size = 0;
  return true;
}

void free_serdata(ddsi_serdata* d) {
  RawSerdata* r = raw(d);
  if (r->pool) r->pool->give(r->block);
  else std::free(r->bytes);
  delete r;
}

size_t print(const ddsi_sertype*, const ddsi_serdata* d, char* buf, size_t size) {
  return static_cast<size_t>(std::snprintf(buf, size, "(%zu bytes of CDR)", raw(d)->size));
}

void get_keyhash(const ddsi_serdata*, ddsi_keyhash* buf, bool) { std::memset(buf, 0, sizeof(*buf)); }

const ddsi_serdata_ops kSerdataOps = [] {
  ddsi_serdata_ops ops{};
  ops.eqkey = eqkey;
  ops.get_size = get_size;
  ops.from_ser = from_ser;
  ops.from_ser_iov = from_ser_iov;
  ops.from_keyhash = from_keyhash;
  ops.from_sample = from_sample;
  ops.to_ser = to_ser;
  ops.to_ser_ref = to_ser_ref;
  ops.to_ser_unref = to_ser_unref;
  ops.to_sample = to_sample;
  ops.to_untyped = to_untyped;
  ops.untyped_to_sample = untyped_to_sample;
  ops.free = free_serdata;
  ops.print = print;
  ops.get_keyhash = get_keyhash;
  return ops;
}();

void free_sertype(ddsi_sertype* tp) {
  ddsi_sertype_fini(tp);
  delete reinterpret_cast<RawSertype*>(tp);
}

void zero_samples(const ddsi_sertype*, void* samples, size_t count) { std::memset(samples, 0, count * sizeof(RawSample)); }

void realloc_samples(void** ptrs, const ddsi_sertype*, void* old, size_t, size_t count) {
  auto* block = static_cast<RawSample*>(std::realloc(old, count * sizeof(RawSample)));
  for (size_t i = 0; i < count; ++i) ptrs[i] = block ? &block[i] : nullptr;
}

void free_samples(const ddsi_sertype*, void** ptrs, size_t, dds_free_op_t op) {
  if ((op & DDS_FREE_ALL_BIT) && ptrs[0]) std::free(ptrs[0]);
}

bool equal(const ddsi_sertype*, const ddsi_sertype*) { return true; }  // same name and ops: same type
uint32_t hash(const ddsi_sertype*) { return 0; }

size_t serialized_size(const ddsi_sertype*, const void* sample) { return static_cast<const RawSample*>(sample)->size; }

bool serialize_into(const ddsi_sertype*, const void* sample, void* dst, size_t dst_size) {
  const auto* s = static_cast<const RawSample*>(sample);
  if (s->size > dst_size) return false;
  std::memcpy(dst, s->data, s->size);
  return true;
}

const ddsi_sertype_ops kSertypeOps = [] {
  ddsi_sertype_ops ops{};
  ops.version = ddsi_sertype_v0;
  ops.free = free_sertype;
  ops.zero_samples = zero_samples;
  ops.realloc_samples = realloc_samples;
  ops.free_samples = free_samples;
  ops.equal = equal;
  ops.hash = hash;
  ops.get_serialized_size = serialized_size;
  ops.serialize_into = serialize_into;
  return ops;
}();

}  // namespace

ddsi_sertype* make_raw_cdr_sertype(const std::string& type_name) {
  auto* t = new RawSertype{};
  ddsi_sertype_init(&t->c, type_name.c_str(), &kSertypeOps, &kSerdataOps, true);
  return &t->c;
}

ddsi_serdata* make_raw_cdr_serdata(const ddsi_sertype* type, const std::uint8_t* data, std::size_t size) {
  ddsrt_iovec_t iov{const_cast<std::uint8_t*>(data), static_cast<ddsrt_iov_len_t>(size)};
  return from_ser_iov(type, SDK_DATA, 1, &iov, size);
}

// With a pool, the body starts 8 bytes into the block (4 unused bytes, then the 4-byte encapsulation header), so
// that 8-byte members are 8-aligned in memory as they are on the wire.
ddsi_serdata* make_cdr_serdata(const ddsi_sertype* type, std::size_t body_size, const CdrBodyWriter& fill,
                               const std::shared_ptr<CdrBufferPool>& pool) {
  constexpr std::size_t kHeader = 4;
  const std::size_t pad = padded_size(body_size) - body_size;
  const std::size_t total = kHeader + body_size + pad;
  if (total > UINT32_MAX) throw std::length_error("a serialized sample of " + std::to_string(total) + " bytes is more than DDS takes");
  auto* d = new RawSerdata{};
  unsigned char* header = nullptr;
  if (pool) {
    constexpr std::size_t kDataStart = 8;
    d->block = pool->take(kDataStart + body_size + pad);
    pool->fill(d->block.capacity);
    d->pool = pool;
    header = d->block.data + kDataStart - kHeader;
  } else {
    d->bytes = static_cast<unsigned char*>(std::malloc(total));
    if (!d->bytes) {
      delete d;
      throw std::bad_alloc();
    }
    header = d->bytes;
  }
  d->bytes = header;
  d->size = total;
  header[0] = 0x00;  // CDR_LE / CDR_BE: the identifier is big-endian on the wire
  header[1] = DDSRT_ENDIAN == DDSRT_LITTLE_ENDIAN ? 0x01 : 0x00;
  header[2] = 0x00;
  header[3] = static_cast<unsigned char>(pad);  // options: how many padding bytes end the data
  try {
    fill(header + kHeader, body_size);
  } catch (...) {
    if (d->pool) d->pool->give(d->block);
    else std::free(d->bytes);
    delete d;
    throw;
  }
  std::memset(header + kHeader + body_size, 0, pad);
  ddsi_serdata_init(&d->c, type, SDK_DATA);
  d->c.hash = type->serdata_basehash;
  return &d->c;
}

const unsigned char* raw_cdr_bytes(const ddsi_serdata* serdata, std::size_t* size) {
  const RawSerdata* r = raw(serdata);
  *size = r->size;
  return r->bytes;
}

}  // namespace gpipm
