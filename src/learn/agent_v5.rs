//! Agents saved in format 5, whose tables also counted each row's visits; read so that
//! agents trained before format 6 still load. Nothing read the counts: they are dropped.

use rand_chacha::ChaCha8Rng;

use super::agent::{AgentFile, StateSpace};
use super::env::EpisodeConfig;
use super::iterative::{StagesData, SwitchRule};
use super::qlambda::QLambdaParams;
use super::qtable::{QTableData, Row};

pub const VERSION: u16 = 5;

#[derive(serde::Deserialize)]
pub struct AgentFileV5 {
    space: StateSpace,
    episode: EpisodeConfig,
    params: QLambdaParams,
    table: TableV5,
    seed: u64,
    curve: Vec<f32>,
    wins: u32,
    rng: ChaCha8Rng,
    episode_stream: ChaCha8Rng,
    stages: Option<StagesV5>,
}

#[derive(serde::Deserialize)]
struct TableV5 {
    keys: Vec<u64>,
    rows: Vec<Row>,
    #[allow(dead_code)]
    visits: Vec<u32>,
}

#[derive(serde::Deserialize)]
struct StagesV5 {
    frozen: Vec<TableV5>,
    rule: SwitchRule,
    switches: Vec<u32>,
}

impl From<TableV5> for QTableData {
    fn from(t: TableV5) -> QTableData {
        QTableData {
            keys: t.keys,
            rows: t.rows,
        }
    }
}

impl From<AgentFileV5> for AgentFile {
    fn from(f: AgentFileV5) -> AgentFile {
        AgentFile {
            space: f.space,
            episode: f.episode,
            params: f.params,
            table: f.table.into(),
            seed: f.seed,
            curve: f.curve,
            wins: f.wins,
            rng: f.rng,
            episode_stream: f.episode_stream,
            stages: f.stages.map(|s| StagesData {
                frozen: s.frozen.into_iter().map(QTableData::from).collect(),
                rule: s.rule,
                switches: s.switches,
            }),
        }
    }
}
