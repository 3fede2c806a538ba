//! One episode of a trial, and its CSV row (shared by the trial files and `episodes.csv`).
//! Floats print in their shortest form that reads back to the same value, so a row read
//! back is the record that was written.

use std::fmt::Write;

use crate::learn::agent::EpisodeOutcome;

/// One episode of a trial: its number and how it went.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct EpisodeRecord {
    /// Numbered from 0 within the trial.
    pub episode: u32,
    pub outcome: EpisodeOutcome,
}

impl EpisodeRecord {
    /// The columns of `write_csv`.
    pub const CSV_HEADER: &'static str =
        "episode,reward,win,distance,kills,coins,ticks,states,dims";

    /// Append the record's CSV fields (no newline); `win` is 0 or 1.
    pub fn write_csv(&self, out: &mut String) {
        let o = &self.outcome;
        let _ = write!(
            out,
            "{},{},{},{},{},{},{},{},{}",
            self.episode,
            o.reward,
            u8::from(o.win),
            o.distance,
            o.kills,
            o.coins,
            o.ticks,
            o.states,
            o.dims
        );
    }

    /// Read the fields `write_csv` wrote.
    pub fn parse_csv(line: &str) -> Result<EpisodeRecord, String> {
        let fields: Vec<&str> = line.split(',').collect();
        let [
            episode,
            reward,
            win,
            distance,
            kills,
            coins,
            ticks,
            states,
            dims,
        ] = fields[..]
        else {
            return Err(format!(
                "expected 9 fields ({}), found {}",
                Self::CSV_HEADER,
                fields.len()
            ));
        };
        fn num<T: std::str::FromStr>(name: &str, s: &str) -> Result<T, String> {
            s.parse()
                .map_err(|_| format!("{name} `{s}` is not a number"))
        }
        Ok(EpisodeRecord {
            episode: num("episode", episode)?,
            outcome: EpisodeOutcome {
                reward: num("reward", reward)?,
                win: match win {
                    "0" => false,
                    "1" => true,
                    _ => return Err(format!("win `{win}` is neither 0 nor 1")),
                },
                distance: num("distance", distance)?,
                kills: num("kills", kills)?,
                coins: num("coins", coins)?,
                ticks: num("ticks", ticks)?,
                states: num("states", states)?,
                dims: num("dims", dims)?,
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_row_reads_back_bit_for_bit() {
        let r = EpisodeRecord {
            episode: 4999,
            outcome: EpisodeOutcome {
                reward: -512.0 + 0.1 + 1e-12,
                win: true,
                distance: 1234.1,
                kills: 3,
                coins: 12,
                ticks: 3000,
                states: 98765,
                dims: 4,
            },
        };
        let mut row = String::new();
        r.write_csv(&mut row);
        assert_eq!(EpisodeRecord::parse_csv(&row), Ok(r));
        assert_eq!(
            EpisodeRecord::parse_csv(&row)
                .unwrap()
                .outcome
                .reward
                .to_bits(),
            r.outcome.reward.to_bits()
        );
        assert!(EpisodeRecord::parse_csv("1,2,3").is_err());
        assert!(EpisodeRecord::parse_csv("1,2,yes,4,5,6,7,8,9").is_err());
    }
}
