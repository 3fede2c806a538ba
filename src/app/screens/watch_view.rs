//! One player, or two side by side, watched on one level: the world, the HUD, what an
//! agent sees or the path the expert plans, and the keys that pause, step, rewind and
//! restart. Two players start from the same level and mode and take the same ticks, so
//! that a person sees what separates them (k = 4 beside the full state, the expert
//! beside an agent); each keeps its own reward, and one whose episode is over waits at
//! its end while the other plays on.

use std::sync::Arc;
use std::time::{Duration, Instant};

use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget, Wrap};

use super::Request;
use super::play::Ending;
use super::watch::{SPEEDS, Watched, choose_level};
use crate::app::background::Background;
use crate::app::choice::PlayChoices;
use crate::app::clock::TickClock;
use crate::app::greedy_run::{Choice, GreedyRun, Moment, Player};
use crate::app::theme::THEME;
use crate::app::widgets::agent_view::{self, AgentView};
use crate::app::widgets::expert_view::ExpertView;
use crate::app::widgets::hud::{episode_spans, fitted_line, pair};
use crate::app::widgets::popup::Popup;
use crate::app::widgets::text::ellipsize;
use crate::app::widgets::world_view::{PathView, WorldView, Zoom};
use crate::engine::world::TICKS_PER_SECOND as GAME_TICKS_PER_SECOND;
use crate::learn::agent::Agent;
use crate::learn::env::EpisodeConfig;

const NORMAL_SPEED: usize = 2;
/// Smallest area with the world and the panel side by side (the HUD above them).
const WIDE_SIZE: (u16, u16) = (agent_view::WIDTH + 36, agent_view::HEIGHT + 2);
/// Smallest area with two players side by side rather than one above the other.
const PAIR_WIDE_SIZE: (u16, u16) = (160, 30);

/// Where watching an agent stands.
pub(super) enum Watching {
    Loading(Background<Result<Box<Ready>, String>>),
    Failed(String),
    Ready(Box<Ready>),
}

/// A player playing, and where its episode started (for a restart).
pub(super) struct Ready {
    run: GreedyRun,
    start: Moment,
}

/// A player watched: who, and where its episode stands.
struct Side {
    agent: Watched,
    watching: Watching,
}

/// One player, or two, on one level.
pub struct Viewer {
    pub choices: PlayChoices,
    /// The player chosen first, then the one beside it.
    sides: Vec<Side>,
    clock: TickClock,
    speed: usize,
    paused: bool,
    /// Tab pressed: the panel hidden, or in a narrow terminal shown in the world's place.
    swapped: bool,
}

impl Side {
    /// Start reading `agent` (the expert needs no file) and setting it on the level.
    fn load(agent: Watched, level: &PlayChoices) -> Side {
        let (watched, level) = (agent.clone(), level.clone());
        let load = Background::once(move || {
            // The expert plays the episodes Play does.
            let run = match watched {
                Watched::Saved(path) => {
                    let agent = Agent::load(&path).map_err(|e| e.to_string())?;
                    let (env, features) = level.start(&agent.episode)?;
                    GreedyRun::new(Player::Agent(Arc::new(agent)), env, features)
                }
                Watched::Expert => {
                    let (env, features) = level.start(&EpisodeConfig::default())?;
                    GreedyRun::new(Player::Expert(Box::default()), env, features)
                }
            };
            Ok(Box::new(Ready {
                start: run.now().clone(),
                run,
            }))
        });
        Side {
            agent,
            watching: Watching::Loading(load),
        }
    }

    /// Take the player if it has been read; whether it was just now.
    fn take_loaded(&mut self) -> bool {
        let Watching::Loading(task) = &self.watching else {
            return false;
        };
        let loaded = task.arrived().next();
        match loaded {
            Some(Ok(ready)) => self.watching = Watching::Ready(ready),
            Some(Err(e)) => self.watching = Watching::Failed(e),
            None => return false,
        }
        true
    }

    fn run(&self) -> Option<&GreedyRun> {
        match &self.watching {
            Watching::Ready(r) => Some(&r.run),
            _ => None,
        }
    }

    fn ready_mut(&mut self) -> Option<&mut Ready> {
        match &mut self.watching {
            Watching::Ready(r) => Some(r),
            _ => None,
        }
    }
}

/// The tick a run shows.
fn tick_of(run: &GreedyRun) -> u32 {
    run.now().env.info().ticks
}

impl Viewer {
    /// Watch `agent` on the level of `choices`, and `beside` it, if given, on the same.
    pub(super) fn new(
        agent: Watched,
        beside: Option<Watched>,
        choices: PlayChoices,
        now: Instant,
    ) -> Viewer {
        let sides = std::iter::once(agent)
            .chain(beside)
            .map(|a| Side::load(a, &choices))
            .collect();
        Viewer {
            choices,
            sides,
            clock: TickClock::new(SPEEDS[NORMAL_SPEED], now),
            speed: NORMAL_SPEED,
            paused: false,
            swapped: false,
        }
    }

    /// The player chosen first.
    pub fn agent(&self) -> &Watched {
        &self.sides[0].agent
    }

    /// The player beside it, if two are watched.
    pub fn beside(&self) -> Option<&Watched> {
        self.sides.get(1).map(|s| &s.agent)
    }

    /// The first player playing, once it is loaded.
    pub fn run(&self) -> Option<&GreedyRun> {
        self.sides[0].run()
    }

    /// The second player playing, once it is loaded.
    pub fn beside_run(&self) -> Option<&GreedyRun> {
        self.sides.get(1).and_then(Side::run)
    }

    /// Whether a player is still being read.
    pub(super) fn loading(&self) -> bool {
        self.sides
            .iter()
            .any(|s| matches!(s.watching, Watching::Loading(_)))
    }

    /// Time stood still (help shown, terminal too small): no ticks are owed for it.
    pub(super) fn hold_clock(&mut self, now: Instant) {
        self.clock.restart(now);
    }

    /// How long until the next tick is due.
    pub(super) fn until_next(&self, now: Instant) -> Duration {
        self.clock.until_next(now)
    }

    pub(super) fn running(&self) -> bool {
        !self.paused
            && self
                .sides
                .iter()
                .filter_map(Side::run)
                .any(|r| r.now().ended.is_none())
    }

    /// The tick shown: the furthest any player has got (one whose episode ended
    /// earlier waits at its end).
    fn tick(&self) -> u32 {
        self.sides
            .iter()
            .filter_map(Side::run)
            .map(tick_of)
            .max()
            .unwrap_or(0)
    }

    /// One tick on for every player at the tick shown; false if none moved.
    fn forward(&mut self) -> bool {
        let t = self.tick();
        let mut moved = false;
        for r in self.sides.iter_mut().filter_map(Side::ready_mut) {
            if tick_of(&r.run) >= t {
                moved |= r.run.forward();
            }
        }
        moved
    }

    /// One tick back for every player at the tick shown.
    fn back(&mut self) {
        let t = self.tick();
        for r in self.sides.iter_mut().filter_map(Side::ready_mut) {
            if tick_of(&r.run) >= t {
                r.run.back();
            }
        }
    }

    /// Back as far as every player keeps: each to its oldest moment, then the ones
    /// further back on to the latest of those, so that both show the same tick.
    fn rewind_all(&mut self) {
        let mut oldest = 0;
        for r in self.sides.iter_mut().filter_map(Side::ready_mut) {
            r.run.rewind_all();
            oldest = oldest.max(tick_of(&r.run));
        }
        for r in self.sides.iter_mut().filter_map(Side::ready_mut) {
            while tick_of(&r.run) < oldest && r.run.forward() {}
        }
    }

    pub(super) fn advance(&mut self, now: Instant) {
        let mut arrived = false;
        for side in &mut self.sides {
            arrived |= side.take_loaded();
        }
        // Both start together, on the first tick after the last is read.
        if self.loading() {
            return;
        }
        if arrived {
            self.clock.restart(now);
            return;
        }
        if !self.running() {
            return;
        }
        for _ in 0..self.clock.due(now) {
            if !self.forward() {
                break;
            }
        }
    }

    /// The viewer's keys; `None` to close it.
    pub(super) fn on_key(&mut self, key: KeyEvent, now: Instant) -> Option<Request> {
        match key.code {
            KeyCode::Esc | KeyCode::Char('q') => return None,
            KeyCode::Char('l') => {
                return Some(choose_level(self.agent().clone(), self.beside().cloned()));
            }
            KeyCode::Tab => self.swapped = !self.swapped,
            KeyCode::Char('+') | KeyCode::Char('=') => {
                self.speed = (self.speed + 1).min(SPEEDS.len() - 1);
                self.clock.set_speed(SPEEDS[self.speed], now);
            }
            KeyCode::Char('-') | KeyCode::Char('_') => {
                self.speed = self.speed.saturating_sub(1);
                self.clock.set_speed(SPEEDS[self.speed], now);
            }
            _ => {}
        }
        if self.loading() || self.sides.iter().all(|s| s.run().is_none()) {
            return Some(Request::None);
        }
        match key.code {
            KeyCode::Char('p') | KeyCode::Char(' ') => {
                self.paused = !self.paused;
                self.clock.restart(now);
            }
            KeyCode::Right | KeyCode::Char('.') => {
                self.paused = true;
                self.forward();
            }
            KeyCode::Left | KeyCode::Char(',') => {
                self.paused = true;
                self.back();
            }
            KeyCode::Home => {
                self.paused = true;
                self.rewind_all();
            }
            KeyCode::Char('r') | KeyCode::Enter => {
                for r in self.sides.iter_mut().filter_map(Side::ready_mut) {
                    r.run.restart(&r.start);
                }
                self.paused = false;
                self.clock.restart(now);
            }
            _ => {}
        }
        Some(Request::None)
    }
}

/// The player, once it is ready; until then, what it is waiting for, in `area`.
fn ready_or_say<'a>(side: &'a Side, area: Rect, buf: &mut Buffer) -> Option<&'a Ready> {
    let name = side.agent.name();
    match &side.watching {
        Watching::Ready(r) => Some(r),
        Watching::Loading(_) => {
            Line::styled(format!(" loading {name}…"), THEME.dim).render(area, buf);
            None
        }
        Watching::Failed(e) => {
            Paragraph::new(vec![
                Line::styled(format!(" {name} cannot be watched:"), THEME.error),
                Line::default(),
                Line::styled(format!(" {e}"), THEME.error),
            ])
            .wrap(Wrap { trim: false })
            .render(area, buf);
            None
        }
    }
}

impl Viewer {
    pub(super) fn render(&self, zoom: Zoom, area: Rect, buf: &mut Buffer) {
        match self.sides.as_slice() {
            [one] => self.render_one(one, zoom, area, buf),
            sides => self.render_pair(sides, zoom, area, buf),
        }
    }

    /// Two players, side by side in a large terminal, else one above the other: each
    /// its HUD and the world (the expert's path drawn over it), with no panel.
    fn render_pair(&self, sides: &[Side], zoom: Zoom, area: Rect, buf: &mut Buffer) {
        let wide = area.width >= PAIR_WIDE_SIZE.0 && area.height >= PAIR_WIDE_SIZE.1;
        let halves = if wide {
            Layout::horizontal([
                Constraint::Fill(1),
                Constraint::Length(1),
                Constraint::Fill(1),
            ])
            .split(area)
        } else {
            Layout::vertical([
                Constraint::Fill(1),
                Constraint::Length(1),
                Constraint::Fill(1),
            ])
            .split(area)
        };
        for (side, half) in sides.iter().zip([halves[0], halves[2]]) {
            let Some(ready) = ready_or_say(side, half, buf) else {
                continue;
            };
            let [hud, world_area] = half.layout(&Layout::vertical([
                Constraint::Length(2),
                Constraint::Fill(1),
            ]));
            self.render_hud(&side.agent.name(), &ready.run, zoom, hud, buf);
            let m = ready.run.now();
            let world = m.env.world();
            WorldView { world, zoom }.render(world_area, buf);
            if let Choice::Expert { path, .. } = &m.choice {
                PathView { world, zoom, path }.render(world_area, buf);
            }
        }
        // A rule between the two, so that neither HUD reads as the other's.
        let rule = halves[1];
        let symbol = if wide { "│" } else { "─" };
        for y in rule.top()..rule.bottom() {
            for x in rule.left()..rule.right() {
                buf[(x, y)].set_symbol(symbol).set_style(THEME.border);
            }
        }
    }

    fn render_one(&self, side: &Side, zoom: Zoom, area: Rect, buf: &mut Buffer) {
        let name = side.agent.name();
        let Some(ready) = ready_or_say(side, area, buf) else {
            return;
        };
        let run = &ready.run;
        let m = run.now();
        let [hud, body] = area.layout(&Layout::vertical([
            Constraint::Length(2),
            Constraint::Fill(1),
        ]));
        // Too small for the world and the panel side by side: they take turns (Tab).
        let narrow = area.width < WIDE_SIZE.0 || area.height < WIDE_SIZE.1;
        let (world_area, panel) = if !narrow && !self.swapped {
            let [world_area, panel] = body.layout(&Layout::horizontal([
                Constraint::Fill(1),
                Constraint::Length(agent_view::WIDTH),
            ]));
            (world_area, Some(panel))
        } else if narrow && self.swapped {
            (Rect::default(), Some(body))
        } else {
            (body, None)
        };
        self.render_hud(&name, run, zoom, hud, buf);
        let world = m.env.world();
        WorldView { world, zoom }.render(world_area, buf);
        match (&m.choice, run.player()) {
            (Choice::Agent { thought, action }, Player::Agent(agent)) => {
                if let Some(panel) = panel {
                    AgentView {
                        space: agent.space(),
                        features: &m.features,
                        thought,
                        action: *action,
                    }
                    .render(panel, buf)
                }
            }
            (
                Choice::Expert {
                    buttons,
                    path,
                    simulated,
                },
                _,
            ) => {
                PathView { world, zoom, path }.render(world_area, buf);
                if let Some(panel) = panel {
                    ExpertView {
                        buttons: *buttons,
                        path,
                        simulated: *simulated,
                        x: world.mario().x,
                    }
                    .render(panel, buf);
                }
            }
            (Choice::Agent { .. }, Player::Expert(_)) => {}
        }
        if let Some(info) = &m.ended {
            let ticks = info.ticks.max(1);
            let row = |k: &str, v: String| {
                Line::from(vec![
                    Span::styled(format!("{k:>18} "), THEME.dim),
                    Span::styled(v, THEME.text),
                ])
            };
            let ending = Ending::of(info);
            let mut lines = vec![
                Line::styled(ending.headline(), ending.style()).centered(),
                Line::default(),
                row("reward", format!("{}", info.total_reward)),
                row("distance", format!("{:.0} px", info.distance)),
                row("kills", info.kills.to_string()),
                row("coins", info.coins.to_string()),
                row("time", format!("{} ticks", info.ticks)),
            ];
            // The expert was never trained.
            if let Player::Agent(_) = run.player() {
                lines.push(row(
                    "seen in training",
                    format!(
                        "{:.0}% of its {} states",
                        100.0 * f64::from(m.visited_ticks) / f64::from(ticks + 1),
                        ticks + 1
                    ),
                ));
            }
            lines.extend([
                Line::default(),
                Line::styled(
                    "  R again · L another level · ← rewind · Esc agents",
                    THEME.dim,
                ),
            ]);
            Popup {
                title: " episode summary ".into(),
                lines,
                width: 56,
            }
            .render(
                if world_area.is_empty() {
                    body
                } else {
                    world_area
                },
                buf,
            );
        }
    }

    fn render_hud(&self, name: &str, run: &GreedyRun, zoom: Zoom, area: Rect, buf: &mut Buffer) {
        let [first, second] = area.layout(&Layout::vertical([1, 1]));
        let m = run.now();
        let (world, info) = (m.env.world(), m.env.info());
        let mut spans = episode_spans(
            info.total_reward,
            info.coins,
            world.time_left().map(|t| t.div_ceil(GAME_TICKS_PER_SECOND)),
            world.mario().mode(),
            world.mario().x,
        );
        if self.paused {
            spans.push(Span::styled(" PAUSED ", THEME.paused));
        }
        // Two players have no room for a summary each: the HUD says how it ended.
        if let (Some(info), true) = (&m.ended, self.sides.len() > 1) {
            let ending = Ending::of(info);
            spans.push(Span::styled(
                format!(" {} ", ending.headline()),
                ending.style(),
            ));
        }
        fitted_line(
            spans,
            vec![
                pair("speed", format!("{}×", SPEEDS[self.speed])),
                pair("scale", zoom.label()),
                pair("tick", info.ticks.to_string()),
                pair("rewind", run.behind().to_string()),
            ],
            first.width,
        )
        .render(first, buf);
        let about = match run.player() {
            Player::Agent(agent) => {
                format!(
                    "({}, {} episodes)",
                    agent.space().phrase(),
                    agent.episodes()
                )
            }
            Player::Expert(_) => "(plans every tick; the dots are its path)".into(),
        };
        let level = format!(
            "{}, {}",
            self.choices.level.label(),
            self.choices.mode.name()
        );
        let name_room = (second.width as usize / 2).max(12);
        let line = fitted_line(
            vec![Span::styled(
                format!(" {}", ellipsize(name, name_room)),
                THEME.title,
            )],
            vec![vec![Span::styled(format!(" {about}"), THEME.dim)]],
            second.width,
        );
        // The level takes what is left, cut with an ellipsis if need be.
        let room = (second.width as usize).saturating_sub(line.width() + 9);
        let mut spans = line.spans;
        if room >= 12 {
            spans.extend(pair("  level", ellipsize(&level, room)));
        }
        Line::from(spans).render(second, buf);
    }
}
