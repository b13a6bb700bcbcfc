#include "io/raw_dataset_write.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <type_traits>

namespace vfs {
namespace {

// Bytes per write: large enough that the per-call cost vanishes, small
// enough that two threads keep the disk's queue busy and the staging
// buffers add little to the peak memory (4 and 8 MiB measured alike here;
// 2 and 32 MiB slower in single runs).
constexpr size_t kBlock = size_t(4) << 20;
static_assert(kBlock % kRawAlignment == 0);

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

struct FreeDeleter {
  void operator()(char* p) const { std::free(p); }
};

// Writes all of [p, p + n) at `offset`; returns the bytes written before a
// failure (errno then set), n on success.
size_t write_fully(int fd, const char* p, size_t n, uint64_t offset) {
  size_t done = 0;
  while (done < n) {
    const ssize_t w = ::pwrite(fd, p + done, n - done, off_t(offset + done));
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return done;
    done += size_t(w);
  }
  return done;
}

// One block of one dataset.
struct Job {
  const RawDataset* set;
  uint64_t first;  // byte offset within the dataset, a multiple of kBlock
  size_t size;
};

class RawWriter {
 public:
  RawWriter(const std::string& path, std::vector<Job> jobs)
      : path_(path),
        jobs_(std::move(jobs)),
        buffered_(::open(path.c_str(), O_WRONLY | O_CLOEXEC)),
        direct_(::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_DIRECT)) {
    if (buffered_.get() < 0)
      throw std::runtime_error("cannot open '" + path + "' to write the datasets: " +
                               std::strerror(errno));
    direct_ok_ = direct_.get() >= 0;  // some file systems (tmpfs) refuse O_DIRECT
  }

  void run(unsigned threads) {
    std::vector<std::thread> helpers;
    try {
      for (unsigned t = 1; t < threads; ++t) helpers.emplace_back([this] { work(); });
    } catch (const std::system_error&) {
      // No thread to be had: the ones running (at least this one) do it all.
    }
    work();
    for (auto& h : helpers) h.join();
    if (!error_.empty()) throw std::runtime_error(error_);
  }

 private:
  void work() {
    std::unique_ptr<char, FreeDeleter> stage(static_cast<char*>(std::aligned_alloc(kRawAlignment, kBlock)));
    if (!stage) return fail("cannot allocate a staging buffer");
    for (size_t k = next_.fetch_add(1); k < jobs_.size() && !failed_; k = next_.fetch_add(1)) {
      const Job& job = jobs_[k];
      try {
        job.set->bytes(job.first, job.size, stage.get());
      } catch (const std::exception& e) {
        return fail("dataset '" + job.set->name + "': " + e.what());
      }
      const uint64_t at = job.set->file_offset + job.first;
      // O_DIRECT needs aligned offsets and lengths: the aligned head of the
      // block goes direct, an unaligned tail (last block only) buffered.
      size_t done = 0;
      if (direct_ok_ && at % kRawAlignment == 0) {
        const size_t aligned = job.size / kRawAlignment * kRawAlignment;
        done = write_fully(direct_.get(), stage.get(), aligned, at);
        if (done < aligned && errno == EINVAL) direct_ok_ = false;  // refused: buffered from now on
        done = done / kRawAlignment * kRawAlignment;
      }
      if (write_fully(buffered_.get(), stage.get() + done, job.size - done, at + done) !=
          job.size - done)
        return fail("cannot write dataset '" + job.set->name + "' into '" + path_ +
                    "': " + std::strerror(errno));
    }
  }

  void fail(const std::string& what) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (error_.empty()) error_ = what;
    failed_ = true;
  }

  std::string path_;
  std::vector<Job> jobs_;
  FileDescriptor buffered_, direct_;
  std::atomic<bool> direct_ok_{false};
  std::atomic<size_t> next_{0};
  std::atomic<bool> failed_{false};
  std::mutex mutex_;
  std::string error_;
};

}  // namespace

float float_at_or_above(double x) {
  if (std::isnan(x)) return float(x);
  if (x > double(FLT_MAX)) return HUGE_VALF;
  if (x < -double(FLT_MAX)) return -FLT_MAX;
  const float f = float(x);  // the nearest
  return double(f) < x ? std::nextafter(f, HUGE_VALF) : f;
}

namespace {

template <class T>
RawBytes bytes_of_rows(uint64_t cols, const RowBlockFill& fill) {
  const uint64_t row_bytes = cols * sizeof(T);
  return [&fill, cols, row_bytes](uint64_t first, size_t n, char* out) {
    if (n == 0) return;
    if (first % sizeof(T) != 0 || n % sizeof(T) != 0)
      throw std::logic_error("rows split inside a value");
    const uint64_t i0 = first / row_bytes, i1 = (first + n + row_bytes - 1) / row_bytes;
    // The rows of one block: a buffer each writer thread keeps from block to
    // block (fresh memory is what costs on this kind of VM).
    thread_local std::vector<double> rows;
    rows.resize((i1 - i0) * cols);
    fill(int64_t(i0), int64_t(i1), rows.data());
    const double* from = rows.data() + (first / sizeof(T) - i0 * cols);
    T* o = reinterpret_cast<T*>(out);
    for (size_t k = 0; k < n / sizeof(T); ++k) {
      if constexpr (std::is_same_v<T, float>) o[k] = float_at_or_above(from[k]);
      else o[k] = from[k];
    }
  };
}

}  // namespace

RawBytes float64_bytes_of_rows(uint64_t cols, const RowBlockFill& fill) {
  return bytes_of_rows<double>(cols, fill);
}
RawBytes float32_bytes_of_rows(uint64_t cols, const RowBlockFill& fill) {
  return bytes_of_rows<float>(cols, fill);
}

void write_raw_datasets(const std::string& path, const std::vector<RawDataset>& sets) {
  std::vector<Job> jobs;
  for (const RawDataset& s : sets)
    for (uint64_t first = 0; first < s.size; first += kBlock)
      jobs.push_back({&s, first, size_t(std::min<uint64_t>(kBlock, s.size - first))});
  if (jobs.empty()) return;
  // Two writers keep the disk busy while the other stages its next block;
  // more measured no faster on two cores.
  const unsigned threads = jobs.size() < 2 ? 1u : std::clamp(std::thread::hardware_concurrency(), 1u, 2u);
  RawWriter(path, std::move(jobs)).run(threads);
}

}  // namespace vfs
