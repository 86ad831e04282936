#pragma once
// The gmsh API is one process-wide state: a session initialises it for one piece of work (a mesh
// read, a grid build) and finalises after. Starting, gmsh sets the process's OpenMP thread count
// to its own General.NumThreads (1 by default); the session restores the caller's, or a flow
// solved after reading or making its grid would run on one thread.
#include <gmsh.h>
#include <omp.h>

namespace evtol::io {

class GmshSession {
 public:
  explicit GmshSession(bool messages = false) : threads_(omp_get_max_threads()) {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", messages ? 1 : 0);
  }
  ~GmshSession() {
    gmsh::finalize();
    omp_set_num_threads(threads_);
  }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

 private:
  int threads_;
};

}  // namespace evtol::io
