//! The controller state for one tick.

use std::fmt;

/// Buttons held during a tick, as a bit set (the original engine's key order).
#[derive(Copy, Clone, Default, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(transparent)]
pub struct Buttons(pub u8);

impl Buttons {
    pub const NONE: Buttons = Buttons(0);
    pub const LEFT: Buttons = Buttons(1 << 0);
    pub const RIGHT: Buttons = Buttons(1 << 1);
    pub const DOWN: Buttons = Buttons(1 << 2);
    pub const JUMP: Buttons = Buttons(1 << 3);
    /// Run, and throw a fireball in fire mode.
    pub const SPEED: Buttons = Buttons(1 << 4);
    pub const UP: Buttons = Buttons(1 << 5);

    #[inline(always)]
    pub fn has(self, b: Buttons) -> bool {
        self.0 & b.0 != 0
    }

    pub fn with(self, b: Buttons, on: bool) -> Buttons {
        if on {
            Buttons(self.0 | b.0)
        } else {
            Buttons(self.0 & !b.0)
        }
    }

    /// Parse the letters L R D J S U (any order) or `-` for none.
    pub fn from_letters(s: &str) -> Result<Buttons, char> {
        let mut b = Buttons::NONE;
        if s == "-" {
            return Ok(b);
        }
        for c in s.chars() {
            b = b | match c.to_ascii_uppercase() {
                'L' => Buttons::LEFT,
                'R' => Buttons::RIGHT,
                'D' => Buttons::DOWN,
                'J' => Buttons::JUMP,
                'S' => Buttons::SPEED,
                'U' => Buttons::UP,
                other => return Err(other),
            };
        }
        Ok(b)
    }
}

impl std::ops::BitOr for Buttons {
    type Output = Buttons;
    fn bitor(self, rhs: Buttons) -> Buttons {
        Buttons(self.0 | rhs.0)
    }
}

impl fmt::Debug for Buttons {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

impl fmt::Display for Buttons {
    /// The letters of [`Buttons::from_letters`].
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.0 == 0 {
            return f.write_str("-");
        }
        for (b, c) in [
            (Buttons::LEFT, 'L'),
            (Buttons::RIGHT, 'R'),
            (Buttons::DOWN, 'D'),
            (Buttons::JUMP, 'J'),
            (Buttons::SPEED, 'S'),
            (Buttons::UP, 'U'),
        ] {
            if self.has(b) {
                write!(f, "{c}")?;
            }
        }
        Ok(())
    }
}

/// Expand a key script: comma-separated runs `COUNT:KEYS`, KEYS as for
/// [`Buttons::from_letters`], e.g. `30:-,40:RS,12:RSJ`. The error names the bad run.
pub fn parse_script(script: &str) -> Result<Vec<Buttons>, String> {
    let mut out = Vec::new();
    for (i, run) in script.split(',').enumerate() {
        let run = run.trim();
        let (count, keys) = run
            .split_once(':')
            .ok_or_else(|| format!("run {} `{run}`: expected COUNT:KEYS", i + 1))?;
        let count: usize = count
            .trim()
            .parse()
            .map_err(|_| format!("run {} `{run}`: `{count}` is not a tick count", i + 1))?;
        let b = Buttons::from_letters(keys.trim()).map_err(|c| {
            format!(
                "run {} `{run}`: `{c}` is not a key (use L R D J S U or -)",
                i + 1
            )
        })?;
        // Compared this way round, a huge count cannot overflow.
        if count > 10_000_000 - out.len() {
            return Err("the script is longer than 10 million ticks".into());
        }
        out.extend(std::iter::repeat_n(b, count));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn letters_round_trip() {
        let b = Buttons::from_letters("rsj").unwrap();
        assert_eq!(b, Buttons::RIGHT | Buttons::SPEED | Buttons::JUMP);
        assert_eq!(b.to_string(), "RJS");
        assert_eq!(Buttons::from_letters("-").unwrap(), Buttons::NONE);
        assert_eq!(Buttons::from_letters("RX"), Err('X'));
    }

    #[test]
    fn scripts_expand_runs_and_name_bad_ones() {
        let s = parse_script("2:-,1:RS").unwrap();
        assert_eq!(
            s,
            vec![
                Buttons::NONE,
                Buttons::NONE,
                Buttons::RIGHT | Buttons::SPEED
            ]
        );
        assert!(parse_script("2:-,x:R").unwrap_err().contains("run 2"));
        assert!(parse_script("3:RQ").unwrap_err().contains("`Q`"));
        assert!(parse_script("3").is_err());
        let huge = parse_script("1:R,18446744073709551615:R").unwrap_err();
        assert!(huge.contains("10 million"), "{huge}");
    }
}
