//! A number typed into a form field, as forms everywhere take it: the first digit
//! typed after the field gains the focus replaces the value, the next ones append.

use ratatui::crossterm::event::KeyCode;

/// Whether the next digit replaces the field's value.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct NumberEntry {
    fresh: bool,
}

impl Default for NumberEntry {
    fn default() -> Self {
        NumberEntry::new()
    }
}

impl NumberEntry {
    /// A field just focused.
    pub fn new() -> NumberEntry {
        NumberEntry { fresh: true }
    }

    /// A form key is about to act: moving the focus (↑ ↓ Tab) makes the next digit
    /// replace the value; changing it otherwise (← → Backspace) makes digits append.
    pub fn before(&mut self, code: KeyCode) {
        match code {
            KeyCode::Up | KeyCode::Down | KeyCode::Tab | KeyCode::BackTab => self.fresh = true,
            KeyCode::Left | KeyCode::Right | KeyCode::Backspace => self.fresh = false,
            _ => {}
        }
    }

    /// `value` with `digit` typed; unchanged if that would pass `max`.
    pub fn type_digit(&mut self, value: u64, digit: u64, max: u64) -> u64 {
        let typed = if self.fresh {
            Some(digit)
        } else {
            value.checked_mul(10).and_then(|v| v.checked_add(digit))
        };
        self.fresh = false;
        typed.filter(|v| *v <= max).unwrap_or(value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn typing_into_a_focused_field_replaces_its_value_then_appends() {
        let mut entry = NumberEntry::new();
        let mut v = 1300;
        for d in [5, 0, 0, 0] {
            v = entry.type_digit(v, d, 1_000_000);
        }
        assert_eq!(v, 5000);
        // Past the most the field takes, the digit is refused.
        assert_eq!(entry.type_digit(999_999, 9, 1_000_000), 999_999);
        entry.before(KeyCode::Down);
        assert_eq!(entry.type_digit(5000, 7, 1_000_000), 7);
        entry.before(KeyCode::Backspace);
        assert_eq!(entry.type_digit(12, 3, 1_000_000), 123);
    }
}
