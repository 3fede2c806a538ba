//! The terminal app: one `App` model holding the screen in view (one state struct per
//! screen), a synchronous loop that reads keys, plays due ticks and draws.
//!
//! Screens ask for changes through [`screens::Action`]; the app owns what outlives a
//! screen: the remembered choices, the input mode, the terminal size, the key list.

pub mod choice;
pub mod clock;
pub mod demo_file;
pub mod input;
pub mod screens;
pub mod terminal;
pub mod theme;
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
use screens::play::{self, PlayState};
use screens::setup::{self, SetupState};
use terminal::{InputChoice, Session};
use theme::THEME;
use widgets::key_hints::{Hint, KeyHints};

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
}

impl Default for AppOptions {
    fn default() -> Self {
        AppOptions {
            input: InputChoice::Auto,
            levels_dir: PathBuf::from("levels"),
            play: None,
            demos_dir: PathBuf::from(demo_file::DEMOS_DIR),
        }
    }
}

/// The screen in view, each with its own state.
pub enum Screen {
    Menu(MenuState),
    Setup(SetupState),
    Levels(LevelsState),
    Play(Box<PlayState>),
}

impl Screen {
    fn name(&self) -> &'static str {
        match self {
            Screen::Menu(_) => "menu",
            Screen::Setup(_) => "play set-up",
            Screen::Levels(_) => "levels",
            Screen::Play(_) => "play",
        }
    }

    fn hints(&self) -> &'static [Hint] {
        match self {
            Screen::Menu(_) => menu::HINTS,
            Screen::Setup(_) => setup::HINTS,
            Screen::Levels(_) => levels::HINTS,
            Screen::Play(p) => p.hints(),
        }
    }

    fn keys(&self) -> &'static [Hint] {
        match self {
            Screen::Menu(_) => menu::KEYS,
            Screen::Setup(_) => setup::KEYS,
            Screen::Levels(_) => levels::KEYS,
            Screen::Play(_) => play::KEYS,
        }
    }

    fn min_size(&self) -> (u16, u16) {
        match self {
            Screen::Menu(_) => menu::MIN_SIZE,
            Screen::Setup(_) => setup::MIN_SIZE,
            Screen::Levels(_) => levels::MIN_SIZE,
            Screen::Play(_) => play::MIN_SIZE,
        }
    }
}

pub struct App {
    pub screen: Screen,
    /// The last choices made, offered again by the next play.
    pub choices: PlayChoices,
    input: InputMode,
    levels_dir: PathBuf,
    demos_dir: PathBuf,
    help: bool,
    quit: bool,
    size: (u16, u16),
}

/// How long the loop sleeps when nothing moves on its own.
const IDLE: Duration = Duration::from_millis(250);

impl App {
    pub fn new(options: &AppOptions, input: InputMode, now: Instant) -> App {
        let choices = options.play.clone().unwrap_or_default();
        let mut app = App {
            screen: Screen::Menu(MenuState::new(choices.clone())),
            choices: choices.clone(),
            input,
            levels_dir: options.levels_dir.clone(),
            demos_dir: options.demos_dir.clone(),
            help: false,
            quit: false,
            size: (80, 24),
        };
        if options.play.is_some() {
            app.apply(Action::Play(choices), now);
        }
        app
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
        };
        self.apply(action, now);
    }

    fn apply(&mut self, action: Action, now: Instant) {
        match action {
            Action::None => {}
            Action::Quit => {
                self.leave_play();
                self.quit = true;
            }
            Action::Back => {
                self.leave_play();
                self.screen = Screen::Menu(MenuState::new(self.choices.clone()));
            }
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
        }
    }

    /// End the episode in play, if any, and remember the choices it ended with.
    fn leave_play(&mut self) {
        if let Screen::Play(p) = &mut self.screen {
            p.stop();
            self.choices = p.choices.clone();
        }
    }

    /// Play the ticks that are due, unless the game cannot be seen.
    pub fn update(&mut self, now: Instant) {
        let visible = !self.help && self.fits(self.size);
        if let Screen::Play(p) = &mut self.screen {
            if visible {
                p.advance(now);
            } else {
                p.hold_clock(now);
            }
        }
    }

    /// How long the loop may wait for a key.
    pub fn timeout(&self, now: Instant) -> Duration {
        match &self.screen {
            Screen::Play(p) if !self.help => p.timeout(now).unwrap_or(IDLE),
            _ => IDLE,
        }
    }

    /// Run until the player quits.
    pub fn run(&mut self, terminal: &mut DefaultTerminal) -> io::Result<()> {
        let size = terminal.size()?;
        self.set_size(size.width, size.height);
        while !self.quit {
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
    app.run(&mut session.terminal)?;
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
            Paragraph::new(vec![
                Line::styled("The terminal is too small for this screen.", THEME.error),
                Line::styled(
                    format!(
                        "It needs {w}×{}; it is {}×{}. Make it larger (the game waits).",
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
        }
        if self.help {
            Help {
                screen: self.screen.name(),
                keys: self.screen.keys(),
            }
            .render(body, buf);
            KeyHints(help::HINTS).render(bar, buf);
        } else {
            KeyHints(self.screen.hints()).render(bar, buf);
        }
    }
}
