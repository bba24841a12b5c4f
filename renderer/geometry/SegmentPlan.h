#pragma once
// The segment counts the dicing of a deforming primitive's first motion sample chose, given
// back, in the order they were chosen, to the dicing of its later samples. Each sample has its
// own size on screen, so measured afresh they would cut into different grids; Embree's motion
// blur needs one topology over all samples, and this gives them the first sample's.
#include <cstddef>
#include <vector>

namespace ribfarm::geometry {

class SegmentPlan {
 public:
  // The count a dicing uses where it measured `measured`: recorded while the first sample is
  // diced; after replay(), the next recorded count (`measured` once they are used up, where a
  // later sample differs in structure: its topology check then refuses it).
  int choose(int measured) {
    if (!replaying_) {
      counts_.push_back(measured);
      return measured;
    }
    return next_ < counts_.size() ? counts_[next_++] : measured;
  }
  // A later sample's dicing starts: the recorded counts from the first.
  void replay() {
    replaying_ = true;
    next_ = 0;
  }

 private:
  std::vector<int> counts_;
  size_t next_ = 0;
  bool replaying_ = false;
};

}  // namespace ribfarm::geometry
