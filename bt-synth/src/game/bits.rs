//! Sets of positions as bitsets.
//!
//! The solver's sets (the universe, the regions its fixpoints compute, the candidates
//! of a wait) are read at scattered positions in every step of every backward search.
//! As a bit per position they are an eighth of a byte array's size, so on a large
//! game they stay in cache, and copying, comparing or combining them over a block of
//! positions is a pass over words.

use std::ops::{Index, Range};

/// A set of positions `0..len`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub(crate) struct Bits {
    words: Vec<u64>,
    len: usize,
}

/// Each word overlapping `range`, with the mask of its bits inside the range.
#[inline]
fn words_of(range: Range<usize>) -> impl Iterator<Item = (usize, u64)> {
    let (start, end) = (range.start, range.end);
    let first = start >> 6;
    let last = if end == start { first } else { (end - 1) >> 6 };
    (first..=last).filter(move |_| end > start).map(move |w| {
        let lo = (w << 6).max(start) - (w << 6);
        let hi = ((w + 1) << 6).min(end) - (w << 6);
        let mask = if hi - lo == 64 {
            u64::MAX
        } else {
            ((1u64 << (hi - lo)) - 1) << lo
        };
        (w, mask)
    })
}

/// The positions inside `range` whose bit is set in `word(w)`, the `w`-th word of a set
/// computed on the fly (say, one set minus another), in order.
#[inline]
pub(crate) fn ones_of(
    range: Range<usize>,
    word: impl Fn(usize) -> u64,
) -> impl Iterator<Item = usize> {
    words_of(range).flat_map(move |(w, mask)| {
        let mut rest = word(w) & mask;
        std::iter::from_fn(move || {
            (rest != 0).then(|| {
                let b = rest.trailing_zeros() as usize;
                rest &= rest - 1;
                (w << 6) + b
            })
        })
    })
}

impl Bits {
    /// The empty set over `len` positions.
    pub(crate) fn new(len: usize) -> Bits {
        Bits {
            words: vec![0; len.div_ceil(64)],
            len,
        }
    }

    /// The set of the positions where `f` holds.
    pub(crate) fn from_fn(len: usize, mut f: impl FnMut(usize) -> bool) -> Bits {
        let mut out = Bits::new(len);
        for (w, word) in out.words.iter_mut().enumerate() {
            let base = w << 6;
            for b in 0..64.min(len - base) {
                *word |= u64::from(f(base + b)) << b;
            }
        }
        out
    }

    /// The set over `len` positions, in groups of `group` (a power of two up to 64 that
    /// divides `len`), whose group `i` holds the bits of `f(i)`: a word at a time, for
    /// sets given per state over each state's valuations.
    pub(crate) fn from_groups(len: usize, group: usize, mut f: impl FnMut(usize) -> u64) -> Bits {
        debug_assert!(group.is_power_of_two() && group <= 64 && len % group == 0);
        let mut out = Bits::new(len);
        let per = 64 / group;
        let mask = if group == 64 {
            u64::MAX
        } else {
            (1 << group) - 1
        };
        let groups = len / group;
        for (w, word) in out.words.iter_mut().enumerate() {
            let first = w * per;
            for j in 0..per.min(groups - first) {
                *word |= (f(first + j) & mask) << (j * group);
            }
        }
        out
    }

    /// The set of the positions marked in `marks`.
    pub(crate) fn from_bools(marks: &[bool]) -> Bits {
        Bits::from_fn(marks.len(), |p| marks[p])
    }

    /// Number of positions the set ranges over.
    pub(crate) fn len(&self) -> usize {
        self.len
    }

    /// Whether `p` is in the set.
    #[inline]
    pub(crate) fn get(&self, p: usize) -> bool {
        self.words[p >> 6] >> (p & 63) & 1 == 1
    }

    /// Add `p`.
    #[inline]
    pub(crate) fn insert(&mut self, p: usize) {
        self.words[p >> 6] |= 1 << (p & 63);
    }

    /// Remove `p`.
    #[inline]
    pub(crate) fn remove(&mut self, p: usize) {
        self.words[p >> 6] &= !(1 << (p & 63));
    }

    /// The positions of the set inside `range`, in order.
    pub(crate) fn ones_in(&self, range: Range<usize>) -> impl Iterator<Item = usize> + '_ {
        ones_of(range, |w| self.words[w])
    }

    /// The positions of the set, in order.
    pub(crate) fn ones(&self) -> impl Iterator<Item = usize> + '_ {
        self.ones_in(0..self.len)
    }

    /// Inside `range`, set each word to `f(word index, word)`; the set is unchanged
    /// outside.
    #[inline]
    pub(crate) fn assign_in(&mut self, range: Range<usize>, mut f: impl FnMut(usize, u64) -> u64) {
        for (w, mask) in words_of(range) {
            let old = self.words[w];
            self.words[w] = (old & !mask) | (f(w, old) & mask);
        }
    }

    /// Add the positions of `src` shifted up by `at` (they must fit).
    pub(crate) fn or_shifted(&mut self, src: &Bits, at: usize) {
        let (q, r) = (at >> 6, at & 63);
        for (i, &w) in src.words.iter().enumerate().filter(|(_, &w)| w != 0) {
            self.words[q + i] |= w << r;
            if r != 0 {
                if let Some(next) = self.words.get_mut(q + i + 1) {
                    *next |= w >> (64 - r);
                }
            }
        }
    }

    /// The set's words.
    #[inline]
    pub(crate) fn words(&self) -> &[u64] {
        &self.words
    }
}

impl Index<usize> for Bits {
    type Output = bool;

    #[inline]
    fn index(&self, p: usize) -> &bool {
        if self.get(p) {
            &true
        } else {
            &false
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Bits;

    /// A set built a group at a time holds the bits each group was given, for every
    /// group size and a length that ends inside a word.
    #[test]
    fn groups_agree_with_positions() {
        for group in [1, 2, 4, 8, 16, 32, 64] {
            let len = group * 37;
            let value = |i: usize| (i as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15);
            let bits = Bits::from_groups(len, group, value);
            for p in 0..len {
                let want = value(p / group) >> (p % group) & 1 == 1;
                assert_eq!(bits[p], want, "group {group}, position {p}");
            }
        }
    }

    /// Range operations agree with a byte per position at unaligned edges.
    #[test]
    fn ranges_agree_with_bytes() {
        let len = 200;
        let marks: Vec<bool> = (0..len).map(|p| (p * 7 + p / 3) % 5 < 2).collect();
        let bits = Bits::from_bools(&marks);
        for (lo, hi) in [
            (0, 0),
            (0, 200),
            (3, 64),
            (63, 65),
            (64, 128),
            (5, 190),
            (199, 200),
        ] {
            let want: Vec<usize> = (lo..hi).filter(|&p| marks[p]).collect();
            assert_eq!(bits.ones_in(lo..hi).collect::<Vec<_>>(), want, "{lo}..{hi}");
            let mut cleared = bits.clone();
            cleared.assign_in(lo..hi, |_, _| 0);
            for p in 0..len {
                assert_eq!(cleared[p], marks[p] && !(lo..hi).contains(&p), "{p}");
            }
        }
        assert_eq!(bits.ones().count(), marks.iter().filter(|&&m| m).count());
        for at in [0, 1, 63, 64, 100] {
            let mut shifted = Bits::new(len + at);
            shifted.or_shifted(&bits, at);
            let want: Vec<usize> = bits.ones().map(|p| p + at).collect();
            assert_eq!(shifted.ones().collect::<Vec<_>>(), want, "shifted by {at}");
        }
    }
}
