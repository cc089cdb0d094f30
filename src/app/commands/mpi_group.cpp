#include "app/commands/mpi_group.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef HAZE_HAVE_MPI
#include <mpi.h>
#endif

namespace haze {

#ifdef HAZE_HAVE_MPI
namespace {
// The exact sums are 16-byte integers; MPI has no such type: a 16-byte block and an
// addition of our own (commutative and associative, so the reduction order cannot
// change the bits).
void addInt128(void* in, void* inout, int* len, MPI_Datatype*) {
  const auto* a = static_cast<const Int128*>(in);
  auto* b = static_cast<Int128*>(inout);
  for (int i = 0; i < *len; ++i) {
    Int128 x, y;
    std::memcpy(&x, a + i, sizeof(x));
    std::memcpy(&y, b + i, sizeof(y));
    y += x;
    std::memcpy(b + i, &y, sizeof(y));
  }
}

class MpiGroup : public PassGroup, public PhotonExchange {
 public:
  MpiGroup() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Type_contiguous(int(sizeof(Int128)), MPI_BYTE, &int128_);
    MPI_Type_commit(&int128_);
    MPI_Op_create(&addInt128, 1, &add_);
  }
  ~MpiGroup() override {
    MPI_Op_free(&add_);
    MPI_Type_free(&int128_);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void agree(double& seconds, bool& interrupted) override {
    MPI_Allreduce(MPI_IN_PLACE, &seconds, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    int flag = interrupted ? 1 : 0;
    MPI_Allreduce(MPI_IN_PLACE, &flag, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
    interrupted = flag != 0;
  }
  RenderState reduce(const RenderState& part) override {
    RenderState out;
    out.nextPass = part.nextPass;
    out.nextSample = part.nextSample;
    out.seconds = part.seconds;
    int64_t counts[3] = {part.passes, part.samples, int64_t(part.nonFinite)}, total[3] = {0, 0, 0};
    MPI_Reduce(counts, total, 3, MPI_INT64_T, MPI_SUM, 0, MPI_COMM_WORLD);
    out.passes = total[0];
    out.samples = total[1];
    out.nonFinite = uint64_t(total[2]);
    out.sum = FilmSum(part.sum.size());
    // In slices: MPI counts are ints.
    const size_t slice = size_t(1) << 24;
    for (size_t at = 0; at < part.sum.size(); at += slice) {
      const int n = int(std::min(slice, part.sum.size() - at));
      MPI_Reduce(part.sum.data() + at, out.sum.data() + at, n, int128_, add_, 0, MPI_COMM_WORLD);
    }
    return out;
  }
  PhotonExchange* photonExchange() override { return this; }
  bool allGather(std::vector<std::string>& chunks, bool interrupted) override {
    int flag = interrupted ? 1 : 0;
    MPI_Allreduce(MPI_IN_PLACE, &flag, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
    // Every chunk's length (each member knows its own), then every member's bytes.
    std::vector<uint64_t> lengths(chunks.size());
    for (size_t c = 0; c < chunks.size(); ++c) lengths[c] = chunks[c].size();
    MPI_Allreduce(MPI_IN_PLACE, lengths.data(), int(lengths.size()), MPI_UINT64_T, MPI_SUM,
                  MPI_COMM_WORLD);
    std::vector<int> counts(size_t(size_), 0), offsets(size_t(size_), 0);
    uint64_t total = 0;
    for (size_t c = 0; c < chunks.size(); ++c) {
      counts[c % size_t(size_)] += int(lengths[c]);
      total += lengths[c];
    }
    if (total > uint64_t(INT32_MAX))
      throw std::runtime_error("MPI photon exchange: a round of more than 2 GiB of photons");
    for (int r = 1; r < size_; ++r)
      offsets[size_t(r)] = offsets[size_t(r) - 1] + counts[size_t(r) - 1];
    std::string mine;
    for (size_t c = size_t(rank_); c < chunks.size(); c += size_t(size_)) mine += chunks[c];
    std::string all(total, '\0');
    MPI_Allgatherv(mine.data(), int(mine.size()), MPI_BYTE, all.data(), counts.data(),
                   offsets.data(), MPI_BYTE, MPI_COMM_WORLD);
    std::vector<size_t> at(offsets.begin(), offsets.end());
    for (size_t c = 0; c < chunks.size(); ++c) {
      size_t r = c % size_t(size_);
      chunks[c] = all.substr(at[r], lengths[c]);
      at[r] += lengths[c];
    }
    return flag != 0;
  }

 private:
  int rank_ = 0, size_ = 1;
  MPI_Datatype int128_;
  MPI_Op add_;
};

std::unique_ptr<MpiGroup>& group() {
  static std::unique_ptr<MpiGroup> g;
  return g;
}
bool& started() {
  static bool s = false;
  return s;
}

bool launchedByMpi() {
  // Set by Open MPI's mpirun, and by launchers speaking PMI or PMIx (srun --mpi=...).
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}
}  // namespace

void startMpi(int& argc, char**& argv) {
  if (!launchedByMpi()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  started() = true;
  group() = std::make_unique<MpiGroup>();
}

int finishMpi(int status) {
  if (!started()) return status;
  if (status != 0 && group()->size() > 1) MPI_Abort(MPI_COMM_WORLD, status);
  group().reset();
  MPI_Finalize();
  return status;
}

PassGroup* mpiGroup() { return group() && group()->size() > 1 ? group().get() : nullptr; }
int mpiRank() { return group() ? group()->rank() : 0; }

#else
void startMpi(int&, char**&) {}
int finishMpi(int status) { return status; }
PassGroup* mpiGroup() { return nullptr; }
int mpiRank() { return 0; }
#endif

}  // namespace haze
