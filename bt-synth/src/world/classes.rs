//! States grouped by label: states with equal labels behave alike in every game and
//! in the planner, so per-state tables hold a class id and per-class tables the rest.

/// Each state's label class (classes numbered in order of first appearance) and each
/// class's label.
#[derive(Clone, Debug)]
pub(crate) struct LabelClasses {
    of: Ids,
    labels: Vec<u64>,
}

/// Class ids, a byte each where there are few classes: every step of every backward
/// search reads them for a state and its neighbours, and a smaller table stays in the
/// cache.
#[derive(Clone, Debug)]
enum Ids {
    Byte(Vec<u8>),
    Word(Vec<u32>),
}

impl LabelClasses {
    /// The classes of the states labelled `labels`.
    pub(crate) fn new(labels: &[u64]) -> LabelClasses {
        let mut ids: std::collections::HashMap<u64, u32> = std::collections::HashMap::new();
        let mut class_labels = Vec::new();
        // Neighbouring states mostly share a label: remember the last one rather than
        // hash every state's.
        let mut last: Option<(u64, u32)> = None;
        let of: Vec<u32> = labels
            .iter()
            .map(|&l| {
                if let Some((ll, c)) = last {
                    if ll == l {
                        return c;
                    }
                }
                let c = *ids.entry(l).or_insert_with(|| {
                    class_labels.push(l);
                    class_labels.len() as u32 - 1
                });
                last = Some((l, c));
                c
            })
            .collect();
        let of = if class_labels.len() <= 256 {
            Ids::Byte(of.into_iter().map(|c| c as u8).collect())
        } else {
            Ids::Word(of)
        };
        LabelClasses {
            of,
            labels: class_labels,
        }
    }

    /// The class of state `s`.
    #[inline]
    pub(crate) fn of(&self, s: u32) -> usize {
        match &self.of {
            Ids::Byte(v) => v[s as usize] as usize,
            Ids::Word(v) => v[s as usize] as usize,
        }
    }

    /// Ask the cache for state `s`'s class.
    #[inline]
    pub(crate) fn prefetch(&self, s: u32) {
        match &self.of {
            Ids::Byte(v) => super::prefetch(v.get(s as usize)),
            Ids::Word(v) => super::prefetch(v.get(s as usize)),
        }
    }

    /// Number of states.
    #[cfg(test)]
    pub(crate) fn num_states(&self) -> usize {
        match &self.of {
            Ids::Byte(v) => v.len(),
            Ids::Word(v) => v.len(),
        }
    }

    /// Each class's label.
    pub(crate) fn labels(&self) -> &[u64] {
        &self.labels
    }
}

#[cfg(test)]
mod tests {
    use super::LabelClasses;

    /// Classes are numbered in order of first appearance, a byte per state up to 256
    /// classes and a word per state past that, and both read back the same way.
    #[test]
    fn classes_number_labels_in_order_of_first_appearance_at_any_count() {
        for distinct in [1u64, 3, 256, 257, 1000] {
            // Runs of equal labels (the cached path) and returns to earlier labels.
            let labels: Vec<u64> = (0..3 * distinct)
                .map(|i| (i / 2) % distinct * 7 + 1)
                .collect();
            let classes = LabelClasses::new(&labels);
            assert_eq!(classes.num_states(), labels.len());
            assert_eq!(classes.labels().len(), distinct as usize);
            for (s, &l) in labels.iter().enumerate() {
                assert_eq!(classes.labels()[classes.of(s as u32)], l, "state {s}");
            }
            let firsts: Vec<u64> = classes.labels().to_vec();
            let mut seen = Vec::new();
            for &l in &labels {
                if !seen.contains(&l) {
                    seen.push(l);
                }
            }
            assert_eq!(firsts, seen);
        }
    }
}
