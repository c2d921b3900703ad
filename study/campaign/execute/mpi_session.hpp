#pragma once
// MPI for the lifetime of one campaign command: initialised on construction, finalised on
// destruction, so that the executor (destroyed first) can still stop the workers.

namespace dmls::campaign {

class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  /// Ends every rank of the job at once, with `code` as the job's exit status.
  [[noreturn]] void abort(int code) const;
  int size() const { return size_; }

 private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace dmls::campaign
