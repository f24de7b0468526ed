#pragma once
// Private to core/: GJK's answer on one piece pair at one placement, remembered for the next queries at the same
// placement. A planner's short test motions from one contact state all start there (MAB-RRT's slide tests: about
// half of the l-bracket's GJK runs in contactTravel). The answer is a function of the two shapes and the
// transform alone, so a repeat gets the same bits; structures are told apart by an id never reused.
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>
#include <LinearMath/btTransform.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace unbolt::detail {

class PairMemo {
public:
    /// compute(result) (GJK's distance of moving piece m placed by tf and fixed piece f of the structures
    /// `owner`), or its answer from the last 32 pairs asked.
    template <typename Compute>
    bool distance(std::uint64_t owner, const btTransform& tf, std::size_t m, std::size_t f,
                  btGjkEpaSolver2::sResults& result, Compute&& compute) {
        btScalar key[12];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) key[3 * i + j] = tf.getBasis()[i][j];
        for (int j = 0; j < 3; ++j) key[9 + j] = tf.getOrigin()[j];
        for (const Entry& e : entries_)
            if (e.owner == owner && e.m == m && e.f == f && std::memcmp(e.key, key, sizeof key) == 0) {
                result = e.result;
                return e.apart;
            }
        Entry& e = entries_[next_];
        next_ = (next_ + 1) % entries_.size();
        e.apart = compute(result);
        e.owner = owner;
        e.m = m;
        e.f = f;
        std::memcpy(e.key, key, sizeof key);
        e.result = result;
        return e.apart;
    }

private:
    struct Entry {
        std::uint64_t owner = 0;  // 0: empty (ids start at 1)
        std::size_t m = 0, f = 0;
        btScalar key[12] = {};
        bool apart = false;
        btGjkEpaSolver2::sResults result{};
    };
    std::array<Entry, 32> entries_{};
    std::size_t next_ = 0;
};

}  // namespace unbolt::detail
