//! The terminal app: one `App` holding the screen in view (a [`screens::Screen`]) and
//! the [`context::Context`] that outlives screens, and a synchronous loop that reads
//! keys, plays due ticks and draws.
//!
//! Screens ask for changes through [`screens::Request`]; the app owns the key list,
//! the terminal size and quitting.

pub mod agent_files;
pub mod background;
pub mod choice;
pub mod clock;
pub mod context;
pub mod demo_file;
pub mod demo_sources;
pub mod greedy_run;
pub mod input;
pub mod number_field;
pub mod screens;
pub mod screenshot;
pub mod svg_frame;
pub mod terminal;
pub mod theme;
pub mod train_stats;
pub mod training;
pub mod widgets;

use std::io;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use ratatui::DefaultTerminal;
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{self, Event, KeyCode, KeyEvent, KeyEventKind, KeyModifiers};
use ratatui::crossterm::execute;
use ratatui::crossterm::terminal::{BeginSynchronizedUpdate, EndSynchronizedUpdate};
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Widget, Wrap};

use choice::{PCA_DIR, PcaChoices, PlayChoices};
use context::Context;
use input::InputMode;
use screens::help::{self, Help};
use screens::menu::MenuState;

use screens::watch::Watched;
use screens::{Request, Screen};
use terminal::{InputChoice, Session};
use theme::THEME;
use training::Training;
use widgets::key_hints::KeyHints;
use widgets::world_view::Zoom;

use crate::experiment::ExperimentConfig;
use crate::experiment::live::cores;

/// How the app starts.
#[derive(Clone, Debug)]
pub struct AppOptions {
    pub input: InputChoice,
    /// Where the team's level files are.
    pub levels_dir: PathBuf,
    /// Open straight on the Play screen with these choices.
    pub play: Option<PlayChoices>,
    /// Where demonstrations are saved.
    pub demos_dir: PathBuf,
    /// Where PCA bases are saved.
    pub pca_dir: PathBuf,
    /// Where trained agents are saved.
    pub agents_dir: PathBuf,
    /// The Train screen's settings; with `start_training`, open on it and start.
    pub training: ExperimentConfig,
    pub start_training: bool,
    /// Training's worker threads.
    pub threads: usize,
    /// Open straight on the Watch screen: this player on this level.
    pub watch: Option<(Watched, PlayChoices)>,
    /// And this one beside it.
    pub watch_beside: Option<Watched>,
}

impl Default for AppOptions {
    fn default() -> Self {
        AppOptions {
            input: InputChoice::Auto,
            levels_dir: PathBuf::from("levels"),
            play: None,
            demos_dir: PathBuf::from(demo_file::DEMOS_DIR),
            pca_dir: PathBuf::from(PCA_DIR),
            agents_dir: PathBuf::from(training::AGENTS_DIR),
            training: training::default_session(),
            start_training: false,
            threads: cores(),
            watch: None,
            watch_beside: None,
        }
    }
}

pub struct App {
    pub screen: Box<dyn Screen>,
    pub ctx: Context,
    help: bool,
    quit: bool,
    size: (u16, u16),
    /// What to print once the terminal is restored (agents saved on quitting).
    farewell: Vec<String>,
}

/// How long the loop sleeps when nothing moves on its own.
const IDLE: Duration = Duration::from_millis(250);
/// How often the screen is drawn while work goes on in the background: 30 a second,
/// which leaves room above 20 when the workers hold every core.
const FRAME: Duration = Duration::from_millis(33);

impl App {
    pub fn new(options: &AppOptions, input: InputMode, now: Instant) -> App {
        let choices = options.play.clone().unwrap_or_default();
        let mut app = App {
            screen: Box::new(MenuState::new()),
            ctx: Context {
                choices: choices.clone(),
                pca: PcaChoices::from_config(&options.training.pca),
                training: Training::new(
                    options.training.clone(),
                    &options.agents_dir,
                    options.threads,
                ),
                watch_choices: options
                    .watch
                    .as_ref()
                    .map_or_else(PlayChoices::default, |(_, c)| c.clone()),
                input,
                levels_dir: options.levels_dir.clone(),
                demos_dir: options.demos_dir.clone(),
                pca_dir: options.pca_dir.clone(),
                agents_dir: options.agents_dir.clone(),
                zoom: Zoom::default(),
            },
            help: false,
            quit: false,
            size: (80, 24),
            farewell: Vec::new(),
        };
        if options.play.is_some() {
            app.apply(screens::play::open(choices), now);
        } else if let Some((agent, choices)) = &options.watch {
            let beside = options.watch_beside.clone();
            app.apply(
                screens::watch::open(agent.clone(), beside, choices.clone()),
                now,
            );
        } else if options.start_training {
            app.apply(screens::train::open(), now);
            app.apply(Request::StartTraining, now);
        }
        app
    }

    /// The screen in view as its own type, if it is one.
    pub fn shown<T: Screen>(&self) -> Option<&T> {
        self.screen.downcast_ref()
    }

    /// What to print once the terminal is restored.
    pub fn farewell(&self) -> &[String] {
        &self.farewell
    }

    pub fn quitting(&self) -> bool {
        self.quit
    }

    pub fn help_shown(&self) -> bool {
        self.help
    }

    /// The terminal's size, for pausing play while it is too small to see.
    pub fn set_size(&mut self, width: u16, height: u16) {
        self.size = (width, height);
    }

    /// Whether the screen fits in `width`×`height`, with the key-hint bar.
    fn fits(&self, (width, height): (u16, u16)) -> bool {
        let (w, h) = self.screen.about().min_size;
        width >= w && height > h
    }

    pub fn on_event(&mut self, event: &Event, now: Instant) {
        match event {
            Event::Key(key) => self.on_key(*key, now),
            Event::Resize(w, h) => self.set_size(*w, *h),
            _ => {}
        }
    }

    pub fn on_key(&mut self, key: KeyEvent, now: Instant) {
        let press = key.kind == KeyEventKind::Press;
        // In raw mode Ctrl-C is a key like any other.
        if press && key.modifiers.contains(KeyModifiers::CONTROL) && key.code == KeyCode::Char('c')
        {
            self.apply(Request::Quit, now);
            return;
        }
        if self.help {
            if press
                && matches!(
                    key.code,
                    KeyCode::Char('?') | KeyCode::Esc | KeyCode::Char('q')
                )
            {
                self.help = false;
            }
            return;
        }
        if press && key.code == KeyCode::Char('?') && !self.screen.typing() {
            self.help = true;
            return;
        }
        if !press && !self.screen.takes_releases() {
            return;
        }
        let key = if self.screen.typing() {
            key
        } else {
            lowercase(key)
        };
        let request = self.screen.on_key(key, &mut self.ctx, now);
        self.apply(request, now);
    }

    fn apply(&mut self, request: Request, now: Instant) {
        let next = match request {
            Request::None => return,
            Request::StartTraining => {
                self.ctx.training.start(now);
                return;
            }
            Request::Quit => {
                self.screen.leave(&mut self.ctx);
                self.farewell = self.ctx.training.shutdown();
                self.quit = true;
                return;
            }
            Request::Back => {
                Box::new(|_: &mut Context, _| -> Box<dyn Screen> { Box::new(MenuState::new()) })
            }
            Request::Open(opener) => opener,
        };
        self.screen.leave(&mut self.ctx);
        self.screen = next(&mut self.ctx, now);
    }

    /// Take what the background has done (training, files) and play the ticks that are
    /// due, unless the game cannot be seen.
    pub fn update(&mut self, now: Instant) {
        let visible = !self.help && self.fits(self.size);
        self.ctx.training.update(now);
        self.screen.advance(&mut self.ctx, now, visible);
    }

    /// How long the loop may wait for a key: until the next tick in play, a frame
    /// while work goes on in the background, else a while.
    pub fn timeout(&self, now: Instant) -> Duration {
        let ticking = if self.help {
            None
        } else {
            self.screen.timeout(now)
        };
        let background = self.ctx.training.active() || self.screen.busy();
        let idle = if background { FRAME } else { IDLE };
        ticking.map_or(idle, |t| t.min(idle))
    }

    /// Run until the player quits.
    pub fn run(&mut self, terminal: &mut DefaultTerminal) -> io::Result<()> {
        let size = terminal.size()?;
        self.set_size(size.width, size.height);
        while !self.quit {
            if background::panicked() {
                return Err(io::Error::other(
                    "a background task panicked (its message is above)",
                ));
            }
            execute!(terminal.backend_mut(), BeginSynchronizedUpdate)?;
            terminal.draw(|frame| frame.render_widget(&*self, frame.area()))?;
            execute!(terminal.backend_mut(), EndSynchronizedUpdate)?;
            if event::poll(self.timeout(Instant::now()))? {
                // Take every event that is waiting before the next frame.
                loop {
                    let event = event::read()?;
                    self.on_event(&event, Instant::now());
                    if self.quit || !event::poll(Duration::ZERO)? {
                        break;
                    }
                }
            }
            self.update(Instant::now());
        }
        Ok(())
    }
}

/// One rule for letters on every screen: the key bars show them in capitals, and
/// Shift-S does what S does, so screens see letters in lower case (text typed into a
/// field is left as it is).
fn lowercase(mut key: KeyEvent) -> KeyEvent {
    if let KeyCode::Char(c) = key.code
        && c.is_ascii_uppercase()
    {
        key.code = KeyCode::Char(c.to_ascii_lowercase());
        key.modifiers.remove(KeyModifiers::SHIFT);
    }
    key
}

/// Open the terminal, run the app, and put the terminal back whatever happens.
pub fn run(options: &AppOptions) -> anyhow::Result<()> {
    let mut session = Session::start(options.input)?;
    let mut app = App::new(options, session.input, Instant::now());
    background::panic_if_testing();
    let result = app.run(&mut session.terminal);
    if result.is_err() {
        // The workers stop with the app; save what they trained first.
        app.farewell = app.ctx.training.shutdown();
    }
    session.end();
    for line in app.farewell() {
        println!("{line}");
    }
    result?;
    Ok(())
}

impl Widget for &App {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let [body, bar] = area.layout(&Layout::vertical([
            Constraint::Fill(1),
            Constraint::Length(1),
        ]));
        if !self.fits((area.width, area.height)) {
            let (w, h) = self.screen.about().min_size;
            // Play and Watch hold their clocks; training goes on.
            let waits = if self.screen.holds_game() {
                " (the game waits)"
            } else {
                ""
            };
            Paragraph::new(vec![
                Line::styled("The terminal is too small for this screen.", THEME.error),
                Line::styled(
                    format!(
                        "It needs {w}×{}; it is {}×{}. Make it larger{waits}.",
                        h + 1,
                        area.width,
                        area.height
                    ),
                    THEME.text,
                ),
            ])
            .wrap(Wrap { trim: true })
            .render(body, buf);
            // Its keys still work (Esc goes back), so the bar shows them.
            KeyHints(self.screen.hints(&self.ctx)).render(bar, buf);
            return;
        }
        self.screen.draw(&self.ctx, body, buf);
        if self.help {
            Help {
                screen: self.screen.about().name,
                keys: self.screen.about().keys,
            }
            .render(body, buf);
            KeyHints(help::HINTS).render(bar, buf);
        } else {
            KeyHints(self.screen.hints(&self.ctx)).render(bar, buf);
        }
    }
}
