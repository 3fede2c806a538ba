//! The Q-table: dense rows of action values, and a map from a state's key to its row.
//! Rows are added in the order states are first seen, so the table (and its save file)
//! is the same whatever the hash map's internal order.

use rustc_hash::FxHashMap;

use super::actions::N_ACTIONS;
use super::huge_pages;

/// Action values of one state (or one tile, with tile coding). In `f64`, as the original
/// learners kept them: in `f32`, near |Q| ≈ 500 an update below about 3·10⁻⁵ is lost.
pub type Row = [f64; N_ACTIONS];

#[derive(Clone, Debug, Default, PartialEq)]
pub struct QTable {
    keys: Vec<u64>,
    rows: Vec<Aligned>,
    index: FxHashMap<u64, u32>,
}

/// A row on a 32-byte boundary: its 96 bytes then always lie in two cache lines, never
/// three, and a state's value reads 32 or 64 rows at scattered places.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
#[repr(C, align(32))]
struct Aligned(Row);

/// The table's contents in a form that serializes without a map: keys and rows in
/// insertion order.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct QTableData {
    pub keys: Vec<u64>,
    pub rows: Vec<Row>,
}

impl QTable {
    pub fn new() -> QTable {
        QTable::default()
    }

    /// The row of `key`, created (all zeros) on first sight.
    #[inline]
    pub fn row_of(&mut self, key: u64) -> u32 {
        let next = self.rows.len() as u32;
        let row = *self.index.entry(key).or_insert(next);
        if row == next {
            self.keys.push(key);
            huge_pages::push(&mut self.rows, Aligned([0.0; N_ACTIONS]));
        }
        row
    }

    /// The row of `key` if the state was ever visited.
    #[inline]
    pub fn find(&self, key: u64) -> Option<u32> {
        self.index.get(&key).copied()
    }

    /// The row at `row`, if there is one (`None` for a row number past the end).
    #[inline(always)]
    pub fn get(&self, row: u32) -> Option<&Row> {
        self.rows.get(row as usize).map(|r| &r.0)
    }

    #[inline(always)]
    pub fn row(&self, row: u32) -> &Row {
        &self.rows[row as usize].0
    }

    #[inline(always)]
    pub fn row_mut(&mut self, row: u32) -> &mut Row {
        &mut self.rows[row as usize].0
    }

    /// Distinct states (or tiles) seen.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    pub fn to_data(&self) -> QTableData {
        QTableData {
            keys: self.keys.clone(),
            rows: self.rows.iter().map(|r| r.0).collect(),
        }
    }

    /// Rebuild from saved data; `None` if its parts disagree (a damaged file).
    pub fn from_data(data: QTableData) -> Option<QTable> {
        if data.keys.len() != data.rows.len() {
            return None;
        }
        let mut index = FxHashMap::default();
        index.reserve(data.keys.len());
        for (i, k) in data.keys.iter().enumerate() {
            if index.insert(*k, i as u32).is_some() {
                return None;
            }
        }
        Some(QTable {
            keys: data.keys,
            rows: data.rows.into_iter().map(Aligned).collect(),
            index,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_made_on_first_sight_and_kept_in_order() {
        let mut t = QTable::new();
        assert_eq!(t.row_of(42), 0);
        assert_eq!(t.row_of(7), 1);
        assert_eq!(t.row_of(42), 0);
        assert_eq!(t.len(), 2);
        assert_eq!(t.find(7), Some(1));
        assert_eq!(t.find(8), None);
        t.row_mut(1)[3] = 1.5;
        let back = QTable::from_data(t.to_data()).unwrap();
        assert_eq!(back, t);
        let mut bad = t.to_data();
        bad.keys.push(1);
        assert!(QTable::from_data(bad).is_none());
        let mut dup = t.to_data();
        dup.keys[1] = 42;
        assert!(QTable::from_data(dup).is_none());
    }
}
