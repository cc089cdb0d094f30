// Processes that trace one pass's photon paths together (MPI ranks; haze render
// --mpi-photons): member r traces the chunks of paths c with c % size() == r, and
// allGather hands every member every chunk's output, so that each one merges them in
// path order into the same maps a single process builds.
#pragma once
#include <string>
#include <vector>

namespace haze {

class PhotonExchange {
 public:
  virtual ~PhotonExchange() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Every member calls it with chunks[c] holding the bytes of the chunks it traced (the
  // others empty) and whether it was interrupted; returns with every chunk's bytes, and
  // whether any member was interrupted.
  virtual bool allGather(std::vector<std::string>& chunks, bool interrupted) = 0;
};

}  // namespace haze
