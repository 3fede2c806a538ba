//! The states an agent has met: for each distinct feature vector, its tiles' rows (and,
//! under the iterative schedule, what the frozen tables say there), so that the
//! projection, the binning and the table look-ups run once per distinct vector rather
//! than once per tick.
//!
//! An open-addressing table whose rows sit at the slot the vector's hash names, not
//! behind an index: the key's probe and the fetch of its rows are independent, so the
//! two cache misses of a look-up overlap instead of following one another. A state is
//! its slot's number.

use super::features::Features;
use super::huge_pages;
use super::prefetch::prefetch;
use super::qtable::Row;

/// Slots: at most half are filled, so that most look-ups end at the first probe (about
/// 1 MB of keys and 16 MB of rows at 32 tilings).
const SLOTS: usize = 1 << 17;
/// Most vectors kept; when full, the cache is emptied at the start of an episode. Only
/// speed depends on it: a vector met again finds the same rows.
const CAPACITY: usize = SLOTS / 2;
/// The key of an empty slot: a vector's key has 37 bits.
const EMPTY: u64 = u64::MAX;

/// A state met: its slot in the cache.
pub type StateId = u32;

#[derive(Clone, Debug, Default)]
pub struct StateCache {
    /// The key of the vector in each slot, `EMPTY` for none (allocated on first use).
    keys: Vec<u64>,
    /// `tilings` rows per slot.
    rows: Vec<u32>,
    tilings: usize,
    /// The frozen tables' values per slot; empty under the fixed schedule.
    frozen: Vec<Row>,
    len: usize,
    /// The last vector looked up: features often stay the same from one tick to the next.
    last: Option<(Features, StateId)>,
}

impl StateCache {
    /// An empty cache for states of `tilings` rows.
    pub fn new(tilings: usize) -> StateCache {
        StateCache {
            tilings,
            ..StateCache::default()
        }
    }

    /// The state of `f`: found, or made by `make`, which writes its rows and returns
    /// the frozen tables' values (if any).
    #[inline]
    pub fn get_or_make(
        &mut self,
        f: &Features,
        make: impl FnOnce(&mut [u32]) -> Option<Row>,
    ) -> StateId {
        if let Some((last, id)) = self.last
            && last == *f
        {
            return id;
        }
        if self.keys.is_empty() {
            self.keys = huge_pages::filled(SLOTS, EMPTY);
            self.rows = huge_pages::filled(SLOTS * self.tilings, 0);
        }
        let key = f.key();
        let mut slot = spread(key) as usize & (SLOTS - 1);
        // Most vectors are where they first probe: fetch their rows while the key is read.
        prefetch(&self.rows[slot * self.tilings], 4 * self.tilings);
        loop {
            let at = self.keys[slot];
            if at == key {
                break;
            }
            if at == EMPTY {
                self.keys[slot] = key;
                self.len += 1;
                if let Some(q) = make(self.slot_rows_mut(slot)) {
                    if self.frozen.is_empty() {
                        self.frozen = huge_pages::filled(SLOTS, [0.0; _]);
                    }
                    self.frozen[slot] = q;
                }
                break;
            }
            slot = (slot + 1) & (SLOTS - 1);
        }
        let id = slot as StateId;
        self.last = Some((*f, id));
        id
    }

    fn slot_rows_mut(&mut self, slot: usize) -> &mut [u32] {
        let start = slot * self.tilings;
        &mut self.rows[start..start + self.tilings]
    }

    #[inline(always)]
    pub fn rows(&self, id: StateId) -> &[u32] {
        let start = id as usize * self.tilings;
        &self.rows[start..start + self.tilings]
    }

    /// What the frozen tables say of the state; `None` under the fixed schedule.
    #[inline(always)]
    pub fn frozen(&self, id: StateId) -> Option<&Row> {
        self.frozen.get(id as usize)
    }

    /// Empty the cache if it is full. Only between episodes: states held during one
    /// must stay valid.
    pub fn trim(&mut self) {
        if self.len >= CAPACITY {
            self.clear(self.tilings);
        }
    }

    /// Forget every state (the rows they name, or the frozen values, changed), for
    /// states of `tilings` rows from now on.
    pub fn clear(&mut self, tilings: usize) {
        self.len = 0;
        self.last = None;
        if tilings == self.tilings {
            self.keys.fill(EMPTY);
        } else {
            // Slots of another size: allocated afresh on first use.
            self.tilings = tilings;
            self.rows = Vec::new();
            self.keys = Vec::new();
        }
    }
}

/// The slot a key starts probing at: its bits mixed (SplitMix64's finalizer), since
/// nearby vectors differ in few low bits.
#[inline(always)]
fn spread(key: u64) -> u64 {
    let mut z = key.wrapping_mul(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_vector_is_made_once_and_found_again() {
        let mut cache = StateCache::new(2);
        let (mut a, b) = (Features::default(), Features([1; 9]));
        a.0[3] = 4;
        let made = std::cell::Cell::new(0);
        let make = |rows: &mut [u32]| {
            made.set(made.get() + 1);
            rows.copy_from_slice(&[made.get(), made.get() + 10]);
            None
        };
        let ia = cache.get_or_make(&a, make);
        let ib = cache.get_or_make(&b, make);
        assert_eq!(cache.get_or_make(&a, make), ia);
        assert_eq!(made.get(), 2);
        assert_eq!(
            (cache.rows(ia), cache.rows(ib)),
            (&[1, 11][..], &[2, 12][..])
        );
        assert_eq!(cache.frozen(ia), None);
        cache.clear(2);
        cache.get_or_make(&b, make);
        assert_eq!(made.get(), 3, "a cleared cache makes states again");
    }

    #[test]
    fn colliding_vectors_keep_their_own_rows_and_a_full_cache_empties() {
        let mut cache = StateCache::new(1);
        let mut ids = Vec::new();
        // More vectors than the cache keeps: distinct rows for each, found again.
        for i in 0..CAPACITY as u32 {
            let mut f = Features::default();
            f.0[4] = (i & 0xff) as u8;
            f.0[5] = (i >> 8) as u8;
            ids.push((
                f,
                cache.get_or_make(&f, |rows| {
                    rows[0] = i;
                    None
                }),
            ));
        }
        for (i, (f, id)) in ids.iter().enumerate() {
            assert_eq!(cache.get_or_make(f, |_| unreachable!()), *id);
            assert_eq!(cache.rows(*id), &[i as u32]);
        }
        cache.trim();
        let mut remade = false;
        cache.get_or_make(&ids[0].0, |_| {
            remade = true;
            None
        });
        assert!(remade, "a full cache is emptied between episodes");
    }
}
