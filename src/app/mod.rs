//! The terminal app: one `App` model holding the screen in view (one state struct per
//! screen), a synchronous loop that reads keys, plays due ticks and draws.
//!
//! Screens ask for changes through [`screens::Action`]; the app owns what outlives a
//! screen: the remembered choices, the input mode, the terminal size, the key list.

pub mod agent_files;
pub mod background;
pub mod choice;
pub mod clock;
pub mod demo_file;
pub mod demo_sources;
pub mod greedy_run;
pub mod input;
pub mod screens;
pub mod terminal;
pub mod theme;
pub mod train_stats;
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

use choice::PlayChoices;
use input::InputMode;
use screens::Action;
use screens::help::{self, Help};
use screens::levels::{self, LevelsState};
use screens::menu::{self, MenuState};
use screens::pca::{self, PcaChoices, PcaState};
use screens::play::{self, PlayState};
use screens::setup::{self, SetupState};
use screens::train::{self, TrainState};
use screens::watch::{self, WatchState};
use terminal::{InputChoice, Session};
use theme::THEME;
use widgets::key_hints::{Hint, KeyHints};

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
    /// Open straight on the Watch screen: this saved agent on this level.
    pub watch: Option<(PathBuf, PlayChoices)>,
}

impl Default for AppOptions {
    fn default() -> Self {
        AppOptions {
            input: InputChoice::Auto,
            levels_dir: PathBuf::from("levels"),
            play: None,
            demos_dir: PathBuf::from(demo_file::DEMOS_DIR),
            pca_dir: PathBuf::from(pca::PCA_DIR),
            agents_dir: PathBuf::from(train::AGENTS_DIR),
            training: train::default_session(),
            start_training: false,
            threads: cores(),
            watch: None,
        }
    }
}

/// The screen in view, each with its own state.
pub enum Screen {
    Menu(MenuState),
    Setup(SetupState),
    Levels(LevelsState),
    Play(Box<PlayState>),
    Pca(Box<PcaState>),
    /// The app keeps the Train screen's state, which trains on behind other screens.
    Train,
    Watch(Box<WatchState>),
}

impl Screen {
    fn name(&self) -> &'static str {
        match self {
            Screen::Menu(_) => "menu",
            Screen::Setup(_) => "play set-up",
            Screen::Levels(_) => "levels",
            Screen::Play(_) => "play",
            Screen::Pca(_) => "PCA",
            Screen::Train => "train",
            Screen::Watch(_) => "watch",
        }
    }

    fn keys(&self) -> &'static [Hint] {
        match self {
            Screen::Menu(_) => menu::KEYS,
            Screen::Setup(_) => setup::KEYS,
            Screen::Levels(_) => levels::KEYS,
            Screen::Play(_) => play::KEYS,
            Screen::Pca(_) => pca::KEYS,
            Screen::Train => train::KEYS,
            Screen::Watch(_) => watch::KEYS,
        }
    }

    fn min_size(&self) -> (u16, u16) {
        match self {
            Screen::Menu(_) => menu::MIN_SIZE,
            Screen::Setup(_) => setup::MIN_SIZE,
            Screen::Levels(_) => levels::MIN_SIZE,
            Screen::Play(_) => play::MIN_SIZE,
            Screen::Pca(_) => pca::MIN_SIZE,
            Screen::Train => train::MIN_SIZE,
            Screen::Watch(_) => watch::MIN_SIZE,
        }
    }
}

pub struct App {
    pub screen: Screen,
    /// The last choices made, offered again by the next play.
    pub choices: PlayChoices,
    /// The demonstrations and scaling PCA is fitted on, and the k picked.
    pub pca: PcaChoices,
    /// The Train screen, kept while others are shown.
    pub train: TrainState,
    /// The level and mode agents were last watched on.
    pub watch_choices: PlayChoices,
    input: InputMode,
    levels_dir: PathBuf,
    demos_dir: PathBuf,
    pca_dir: PathBuf,
    agents_dir: PathBuf,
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
        let pca = PcaChoices::from_config(&options.training.pca);
        let mut app = App {
            screen: Screen::Menu(MenuState::new(choices.clone())),
            choices: choices.clone(),
            pca,
            train: TrainState::new(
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
            help: false,
            quit: false,
            size: (80, 24),
            farewell: Vec::new(),
        };
        if options.play.is_some() {
            app.apply(Action::Play(choices), now);
        } else if let Some((agent, choices)) = &options.watch {
            app.apply(
                Action::Watch {
                    agent: agent.clone(),
                    choices: choices.clone(),
                },
                now,
            );
        } else if options.start_training {
            app.apply(Action::OpenTrain, now);
            app.train.start(now);
        }
        app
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
        let (w, h) = self.screen.min_size();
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
            self.apply(Action::Quit, now);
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
        let typing = matches!(&self.screen, Screen::Setup(s) if s.typing());
        if press && key.code == KeyCode::Char('?') && !typing {
            self.help = true;
            return;
        }
        let action = match &mut self.screen {
            // Play takes releases and repeats too: they drive the held-key tracker.
            Screen::Play(p) => p.on_key(key, now),
            _ if key.kind == KeyEventKind::Release => Action::None,
            Screen::Menu(m) => m.on_key(key),
            Screen::Setup(s) => s.on_key(key),
            Screen::Levels(l) => l.on_key(key),
            Screen::Pca(p) => p.on_key(key),
            Screen::Train => self.train.on_key(key, now),
            Screen::Watch(w) => w.on_key(key, now),
        };
        self.apply(action, now);
    }

    fn apply(&mut self, action: Action, now: Instant) {
        if action != Action::None {
            self.leave();
        }
        match action {
            Action::None => {}
            Action::Quit => {
                self.farewell = self.train.shutdown();
                self.quit = true;
            }
            Action::Back => self.screen = Screen::Menu(self.menu()),
            Action::OpenLevels => {
                self.screen =
                    Screen::Levels(LevelsState::new(&self.levels_dir, self.choices.clone()))
            }
            Action::OpenSetup(choices) => self.screen = Screen::Setup(SetupState::new(choices)),
            Action::Play(choices) => {
                self.choices = choices.clone();
                match PlayState::new(choices.clone(), self.input, &self.demos_dir, now) {
                    Ok(play) => self.screen = Screen::Play(Box::new(play)),
                    Err(e) => {
                        let mut setup = SetupState::new(choices);
                        setup.error = Some(e);
                        self.screen = Screen::Setup(setup);
                    }
                }
            }
            Action::OpenPca => {
                self.screen = Screen::Pca(Box::new(PcaState::new(
                    &self.demos_dir,
                    &self.pca_dir,
                    self.pca.clone(),
                )))
            }
            Action::OpenTrain => {
                if !self.train.active() {
                    self.train.use_pca(&self.pca);
                }
                self.screen = Screen::Train;
            }
            Action::OpenWatch => {
                self.screen = Screen::Watch(Box::new(WatchState::new(&self.agents_dir)))
            }
            Action::ChooseWatchLevel(agent) => {
                self.screen =
                    Screen::Setup(SetupState::for_watch(self.watch_choices.clone(), agent))
            }
            Action::Watch { agent, choices } => {
                self.watch_choices = choices.clone();
                self.screen = Screen::Watch(Box::new(WatchState::watching(
                    &self.agents_dir,
                    agent,
                    choices,
                    now,
                )));
            }
        }
    }

    /// The menu, with how the training behind it is going.
    fn menu(&self) -> MenuState {
        MenuState {
            training: self.train.status(),
            ..MenuState::new(self.choices.clone())
        }
    }

    /// Before another screen replaces this one: end the episode in play, if any, and
    /// remember the choices this screen ends with.
    fn leave(&mut self) {
        match &mut self.screen {
            Screen::Play(p) => {
                p.stop();
                self.choices = p.choices.clone();
            }
            Screen::Pca(p) => self.pca = p.choices.clone(),
            _ => {}
        }
    }

    /// Take what the background has done (training, files) and play the ticks that are
    /// due, unless the game cannot be seen.
    pub fn update(&mut self, now: Instant) {
        let visible = !self.help && self.fits(self.size);
        self.train.update(now);
        match &mut self.screen {
            Screen::Play(p) if visible => p.advance(now),
            Screen::Play(p) => p.hold_clock(now),
            Screen::Watch(w) if visible => w.update(now),
            Screen::Watch(w) => w.hold_clock(now),
            Screen::Pca(p) => p.update(),
            Screen::Menu(m) => m.training = self.train.status(),
            _ => {}
        }
    }

    /// How long the loop may wait for a key: until the next tick in play, a frame
    /// while work goes on in the background, else a while.
    pub fn timeout(&self, now: Instant) -> Duration {
        let ticking = match &self.screen {
            Screen::Play(p) if !self.help => p.timeout(now),
            Screen::Watch(w) if !self.help => w.timeout(now),
            _ => None,
        };
        let background = self.train.active()
            || match &self.screen {
                Screen::Pca(p) => p.busy(),
                Screen::Watch(w) => w.busy(),
                _ => false,
            };
        let idle = if background { FRAME } else { IDLE };
        ticking.map_or(idle, |t| t.min(idle))
    }

    fn hints(&self) -> &'static [Hint] {
        match &self.screen {
            Screen::Menu(_) => menu::HINTS,
            Screen::Setup(s) => s.hints(),
            Screen::Levels(_) => levels::HINTS,
            Screen::Play(p) => p.hints(),
            Screen::Pca(_) => pca::HINTS,
            Screen::Train => self.train.hints(),
            Screen::Watch(w) => w.hints(),
        }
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

/// Open the terminal, run the app, and put the terminal back whatever happens.
pub fn run(options: &AppOptions) -> anyhow::Result<()> {
    let mut session = Session::start(options.input)?;
    let mut app = App::new(options, session.input, Instant::now());
    background::panic_if_testing();
    let result = app.run(&mut session.terminal);
    if result.is_err() {
        // The workers stop with the app; save what they trained first.
        app.farewell = app.train.shutdown();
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
            let (w, h) = self.screen.min_size();
            // Play and Watch hold their clocks; training goes on.
            let waits = match self.screen {
                Screen::Play(_) | Screen::Watch(_) => " (the game waits)",
                _ => "",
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
            KeyHints(&[("Ctrl-C", "quit")]).render(bar, buf);
            return;
        }
        match &self.screen {
            Screen::Menu(s) => s.render(body, buf),
            Screen::Setup(s) => s.render(body, buf),
            Screen::Levels(s) => s.render(body, buf),
            Screen::Play(s) => s.as_ref().render(body, buf),
            Screen::Pca(s) => s.as_ref().render(body, buf),
            Screen::Train => self.train.render(body, buf),
            Screen::Watch(s) => s.as_ref().render(body, buf),
        }
        if self.help {
            Help {
                screen: self.screen.name(),
                keys: self.screen.keys(),
            }
            .render(body, buf);
            KeyHints(help::HINTS).render(bar, buf);
        } else {
            KeyHints(self.hints()).render(bar, buf);
        }
    }
}
