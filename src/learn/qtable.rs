//! The Q-table: dense rows of action values, and a map from a state's key to its row.
//! Rows are added in the order states are first seen, so the table (and its save file)
//! is the same whatever the hash map's internal order.

use rustc_hash::FxHashMap;

use super::actions::N_ACTIONS;

/// Action values of one state (or one tile, with tile coding). In `f64`, as the original
/// learners kept them: in `f32`, near |Q| ≈ 500 an update below about 3·10⁻⁵ is lost.
pub type Row = [f64; N_ACTIONS];

#[derive(Clone, Debug, Default, PartialEq)]
pub struct QTable {
    keys: Vec<u64>,
    rows: Vec<Row>,
    visits: Vec<u32>,
    index: FxHashMap<u64, u32>,
}

/// The table's contents in a form that serializes without a map: keys and rows in
/// insertion order.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct QTableData {
    pub keys: Vec<u64>,
    pub rows: Vec<Row>,
    pub visits: Vec<u32>,
}

impl QTable {
    pub fn new() -> QTable {
        QTable::default()
    }

    /// The row of `key`, created (all zeros) on first sight; counts a visit.
    #[inline]
    pub fn visit(&mut self, key: u64) -> u32 {
        let next = self.rows.len() as u32;
        let row = *self.index.entry(key).or_insert(next);
        if row == next {
            self.keys.push(key);
            self.rows.push([0.0; N_ACTIONS]);
            self.visits.push(0);
        }
        self.visits[row as usize] = self.visits[row as usize].saturating_add(1);
        row
    }

    /// Count another visit of a row already found.
    #[inline(always)]
    pub fn revisit(&mut self, row: u32) {
        self.visits[row as usize] = self.visits[row as usize].saturating_add(1);
    }

    /// The row of `key` if the state was ever visited.
    #[inline]
    pub fn find(&self, key: u64) -> Option<u32> {
        self.index.get(&key).copied()
    }

    #[inline(always)]
    pub fn row(&self, row: u32) -> &Row {
        &self.rows[row as usize]
    }

    #[inline(always)]
    pub fn row_mut(&mut self, row: u32) -> &mut Row {
        &mut self.rows[row as usize]
    }

    /// Times the state of `row` was visited.
    pub fn visits(&self, row: u32) -> u32 {
        self.visits[row as usize]
    }

    /// Distinct states (or tiles) seen.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// Heap bytes the table holds, roughly.
    pub fn memory(&self) -> usize {
        self.rows.capacity() * std::mem::size_of::<Row>()
            + (self.keys.capacity() + self.index.capacity()) * 8
            + self.visits.capacity() * 4
            + self.index.capacity() * 4
    }

    pub fn to_data(&self) -> QTableData {
        QTableData {
            keys: self.keys.clone(),
            rows: self.rows.clone(),
            visits: self.visits.clone(),
        }
    }

    /// Rebuild from saved data; `None` if its parts disagree (a damaged file).
    pub fn from_data(data: QTableData) -> Option<QTable> {
        if data.keys.len() != data.rows.len() || data.keys.len() != data.visits.len() {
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
            rows: data.rows,
            visits: data.visits,
            index,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_made_on_first_visit_and_kept_in_order() {
        let mut t = QTable::new();
        assert_eq!(t.visit(42), 0);
        assert_eq!(t.visit(7), 1);
        assert_eq!(t.visit(42), 0);
        assert_eq!(t.visits(0), 2);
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
