//! The level text format: legend, inference of start and exit, annotations, errors, round
//! trips, the public corpus, and inputs that must never panic.

mod common;

use std::path::Path;

use mario_pca::engine::level_text::{parse, parse_file, print};
use mario_pca::engine::tile::ALL_TILES;
use mario_pca::engine::{BlockCoins, EnemyKind, EnemySpawn, Level, Theme, Tile};
use proptest::prelude::*;

fn level(text: &str) -> Level {
    parse(text.as_bytes(), "test.txt").unwrap_or_else(|e| panic!("{e}"))
}

fn error(text: impl AsRef<[u8]>) -> String {
    match parse(text.as_ref(), "bad.txt") {
        Ok(l) => panic!("parsed into {l:?}"),
        Err(e) => e.to_string(),
    }
}

fn spawn(x: i32, y: i32, kind: EnemyKind) -> EnemySpawn {
    EnemySpawn { x, y, kind }
}

/// Every canonical character, the start and exit marked, a flower pipe, both annotations.
const CANONICAL: &str = "\
-M--o-gGkKrRyYw-F
--?Q12DSCUL%T>B--
-X#|-----|--[]b--
XXXXXXXXXXXXXXXXX
;theme castle
;coins 3 1 7
";

#[test]
fn the_canonical_text_reads_every_character_and_prints_back_unchanged() {
    let l = level(CANONICAL);
    assert_eq!((l.width(), l.height()), (17, 4));
    let row1 = [
        Tile::Empty,
        Tile::Empty,
        Tile::QuestionPowerUp,
        Tile::QuestionCoins,
        Tile::HiddenOneUp,
        Tile::HiddenCoin,
        Tile::Used,
        Tile::Brick,
        Tile::BrickCoin,
        Tile::BrickPowerUp,
        Tile::BrickOneUp,
        Tile::Platform,
        Tile::PipeTopLeft,
        Tile::PipeTopRight,
        Tile::CannonHead,
    ];
    for (x, t) in row1.iter().enumerate() {
        assert_eq!(l.tile(x as i32, 1), *t, "column {x}");
    }
    let row2 = [Tile::Ground, Tile::Block, Tile::PlatformBack];
    for (x, t) in row2.iter().enumerate() {
        assert_eq!(l.tile(x as i32 + 1, 2), *t);
    }
    assert_eq!(l.tile(12, 2), Tile::PipeLeft);
    assert_eq!(l.tile(13, 2), Tile::PipeRight);
    assert_eq!(l.tile(14, 2), Tile::CannonNeck);
    assert_eq!(l.tile(4, 0), Tile::Coin);
    use EnemyKind::*;
    let creatures = [
        Goomba,
        GoombaWinged,
        GreenKoopa,
        GreenKoopaWinged,
        RedKoopa,
        RedKoopaWinged,
        Spiky,
        SpikyWinged,
        WaveGoomba,
    ];
    let mut want: Vec<_> = (6..).zip(creatures).map(|(x, k)| spawn(x, 0, k)).collect();
    want.push(spawn(12, 1, Flower));
    want.sort();
    assert_eq!(l.enemies(), want);
    assert_eq!(l.start(), (1, 0));
    assert_eq!(l.exit(), (16, 0));
    assert_eq!(l.theme(), Theme::Castle);
    assert_eq!(
        l.block_coins(),
        [BlockCoins {
            x: 3,
            y: 1,
            coins: 7
        }]
    );
    assert_eq!(print(&l), CANONICAL);
}

#[test]
fn aliases_read_as_their_canonical_characters() {
    let l = level("E@!*-\n-----\n----*\n----*\nXXXX*\n");
    assert_eq!(l.enemies(), [spawn(0, 0, EnemyKind::Goomba)]);
    assert_eq!(l.tile(1, 0), Tile::QuestionPowerUp);
    assert_eq!(l.tile(2, 0), Tile::QuestionCoin);
    // A `*` is a head at the top of its run, neck below.
    assert_eq!(l.tile(3, 0), Tile::CannonHead);
    assert_eq!(l.tile(4, 2), Tile::CannonHead);
    assert_eq!(l.tile(4, 3), Tile::CannonNeck);
    assert_eq!(l.tile(4, 4), Tile::CannonNeck);
    assert_eq!(print(&l), "g?QB-\n-----\n----B\n----b\nXXXXb\n");
}

#[test]
fn pipes_pair_up_from_the_left_and_only_a_top_left_t_holds_a_flower() {
    let l = level("TtTttT-T\ntttttt-t\n");
    assert_eq!(print(&l), "T>T><>-T\n[][][]-[\n");
    let flowers: Vec<_> = l.enemies().iter().map(|e| (e.x, e.y)).collect();
    assert_eq!(flowers, [(0, 0), (2, 0), (7, 0)]);
    // A `T` in a pipe's body or right half is plain pipe.
    let l = level("tT\nTt\n");
    assert!(l.enemies().is_empty());
    assert_eq!(print(&l), "<>\n[]\n");
}

#[test]
fn without_m_mario_starts_on_the_first_floor_of_column_0() {
    // From the bottom: the pit row, then the ground, then the brick; the row above that.
    let l = level("--\n--\nS-\nX-\n--\n");
    assert_eq!(l.start(), (0, 1));
    // Hidden blocks and coins are no floor; 1-up bricks and cannon necks are.
    assert_eq!(level("-\n2\no\nX\n").start(), (0, 2));
    assert_eq!(level("-\nL\n").start(), (0, 0));
    assert_eq!(level("-\nb\n").start(), (0, 0));
    // No floor: above the map.
    assert_eq!(level("-\n-\n").start(), (0, -1));
    assert_eq!(level("X\nX\n").start(), (0, -1));
}

#[test]
fn without_f_the_exit_is_the_last_columns_first_floor_or_its_bottom_row() {
    assert_eq!(level("---\n---\n-XX\n").exit(), (2, 1));
    assert_eq!(level("---\n---\nXX-\n").exit(), (2, 2));
    assert_eq!(level("--X\n--X\nXXX\n").exit(), (2, 2));
}

#[test]
fn m_and_f_are_omitted_from_the_print_where_they_are_inferred() {
    let l = level("M-F\nXXX\n");
    assert_eq!((l.start(), l.exit()), ((0, 0), (2, 0)));
    assert_eq!(print(&l), "---\nXXX\n");
    // The last `M` counts, as in the framework.
    let l = level("M-M\nXXX\n");
    assert_eq!(l.start(), (2, 0));
    assert_eq!(print(&l), "--M\nXXX\n");
}

#[test]
fn an_inside_corner_counts_as_the_ground_it_prints_as_where_the_exit_is_inferred() {
    // The X at column 2, row 3 is an inside corner, which stops nothing in play; the
    // parser, reading an X, puts the exit on top of the ground, so the print needs no F.
    let text = "---\n---\n--X\n-XX\nXXX\n";
    let l = level(text);
    assert_eq!(l.tile(2, 3), Tile::GroundCorner);
    assert_eq!(l.exit(), (2, 1));
    assert_eq!(print(&l), text);
    // An exit elsewhere still gets its F.
    let text = "--F\n---\n--X\n-XX\nXXX\n";
    assert_eq!(level(text).exit(), (2, 0));
    assert_eq!(print(&level(text)), text);
}

#[test]
fn ragged_rows_crlf_and_blank_lines() {
    let l = level("\r\n--\r\n\r\n-X-\r\nX\r\n\r\n\r\n;theme underground\r\n\r\n");
    assert_eq!((l.width(), l.height()), (3, 5));
    assert_eq!(l.tile(2, 3), Tile::Empty);
    assert_eq!(l.theme(), Theme::Underground);
    assert_eq!(print(&l), "---\n---\n---\n-X-\nX--\n;theme underground\n");
    // No trailing newline, a byte-order mark, and a one-cell level.
    assert_eq!(level("\u{feff}X-\n-X").height(), 2);
    assert_eq!(print(&level("-")), "-\n");
}

#[test]
fn annotations_accept_extra_spaces_and_explicit_defaults() {
    let l = level("Q!\n;  coins  1 0   255 \n;theme overground\n");
    assert_eq!(l.coins_in_block(1, 0), 255);
    assert_eq!(l.tile(1, 0), Tile::QuestionCoins);
    assert_eq!(l.tile(0, 0), Tile::QuestionCoin);
    assert_eq!(print(&l), "QQ\n;coins 1 0 255\n");
}

#[test]
fn errors_name_the_file_line_and_column() {
    let cases: [(&[u8], &str); 11] = [
        (b"", "1:1: empty level"),
        (b"\n\r\n\n", "1:1: empty level"),
        (b";theme castle\n", "1:1: empty level"),
        (b"---\n--x-\n", "2:3: 'x' is not in the legend"),
        (
            "-X-\n-é\n".as_bytes(),
            "2:2: 'é' (U+00E9) is not in the legend",
        ),
        (
            b"--\n-\xff-\n",
            "2:2: not a text file: byte 0xFF is not UTF-8",
        ),
        (
            b"-\x00\n",
            "1:2: control character 0x00 is not in the legend",
        ),
        (b"-\t-\n", "1:2: a tab is not in the legend"),
        (b"- \n", "1:2: a space is not in the legend"),
        (
            b"-\r-\n",
            "1:2: control character 0x0D is not in the legend",
        ),
        (
            b"--\n;theme castle\n-X\n",
            "3:1: a map row after the `;` lines",
        ),
    ];
    for (text, want) in cases {
        assert_eq!(error(text), format!("bad.txt:{want}"));
    }
}

#[test]
fn bad_annotations_point_at_the_offending_word() {
    let cases = [
        (
            ";\n",
            "2:2: expected `theme`, `coins` or `creature` after `;`",
        ),
        (
            ";size 3\n",
            "2:2: unknown annotation `;size`; expected `;theme`, `;coins` or `;creature`",
        ),
        (
            ";theme  lava\n",
            "2:9: unknown theme `lava`; expected overground, underground or castle",
        ),
        (
            ";theme\n",
            "2:7: expected a theme: overground, underground or castle",
        ),
        (
            ";theme castle\n;theme castle\n",
            "3:8: a second `;theme` (the first is on line 2)",
        ),
        (";theme castle x\n", "2:15: unexpected `x` at the end"),
        (";theme\tcastle\n", "2:7: a tab in an annotation"),
        (";coins 1 0\n", "2:11: expected the number of coins"),
        (
            ";coins 1 -1 3\n",
            "2:10: expected a whole number, found `-1`",
        ),
        (
            ";coins 9 0 3\n",
            "2:8: column 9 is outside the map (columns 0 to 3)",
        ),
        (
            ";coins 1 99999999999999999999999 3\n",
            "2:10: row 99999999999999999999999 is outside the map (rows 0 to 0)",
        ),
        (
            ";coins 0 0 3\n",
            "2:8: the cell at column 0, row 0 is not a `Q` block",
        ),
        (
            ";coins 1 0 1\n",
            "2:12: a block holds 2 to 255 coins, not 1",
        ),
        (
            ";coins 1 0 256\n",
            "2:12: a block holds 2 to 255 coins, not 256",
        ),
        (
            ";coins 1 0 3\n;coins 1 0 4\n",
            "3:8: a second coin count for this block (the first is on line 2)",
        ),
        (
            ";creature 0 0\n",
            "2:14: expected a creature's letter (g E G k K r R y Y w)",
        ),
        (
            ";creature 0 0 T\n",
            "2:15: `T` is not a creature's letter; expected one of g E G k K r R y Y w",
        ),
        (
            ";creature 0 0 gg\n",
            "2:15: `gg` is not a creature's letter; expected one of g E G k K r R y Y w",
        ),
        (
            ";creature 4 0 g\n",
            "2:11: column 4 is outside the map (columns 0 to 3)",
        ),
        (
            ";creature 3 0 k\n",
            "2:11: a second creature in the cell at column 3, row 0",
        ),
        (
            ";creature 0 0 k\n;creature 0 0 r\n",
            "3:11: a second creature in the cell at column 0, row 0",
        ),
    ];
    for (notes, want) in cases {
        assert_eq!(error(format!("XQ-g\n{notes}")), format!("bad.txt:{want}"));
    }
}

#[test]
fn an_unreadable_file_is_an_error_naming_it() {
    let e = parse_file(Path::new("/nonexistent/level.txt")).unwrap_err();
    assert_eq!((e.line, e.column), (0, 0));
    assert!(
        e.to_string()
            .starts_with("/nonexistent/level.txt: cannot read the file: "),
        "{e}"
    );
}

#[test]
fn every_corpus_level_parses_at_200_by_16() {
    let Some(files) = common::corpus_levels() else {
        return;
    };
    for path in files {
        let l = parse_file(&path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!((l.width(), l.height()), (200, 16), "{}", path.display());
        assert_eq!(parse(print(&l).as_bytes(), "printed").unwrap(), l);
    }
}

/// A level as the generator makes them: start (2,2), a flower pipe, multi-coin blocks.
fn generated_style(theme: Theme) -> Level {
    let (w, h) = (12, 6);
    let mut tiles = vec![Tile::Empty; w * h];
    let mut set = |x: usize, y: usize, t: Tile| tiles[x * h + y] = t;
    for x in 0..w {
        set(x, 5, Tile::Ground);
    }
    for (x, y, t) in [
        (4, 2, Tile::QuestionCoins),
        (5, 2, Tile::QuestionCoins),
        (6, 2, Tile::QuestionCoin),
        (8, 3, Tile::PipeTopLeft),
        (9, 3, Tile::PipeTopRight),
        (8, 4, Tile::PipeLeft),
        (9, 4, Tile::PipeRight),
    ] {
        set(x, y, t);
    }
    let coins = vec![
        BlockCoins {
            x: 5,
            y: 2,
            coins: 9,
        },
        BlockCoins {
            x: 4,
            y: 2,
            coins: 2,
        },
    ];
    // Creatures inside tiles, as the original's x-jitter leaves them: in the ground, in a
    // "?" block, in a pipe.
    let enemies = vec![
        spawn(8, 3, EnemyKind::Flower),
        spawn(3, 4, EnemyKind::Goomba),
        spawn(1, 5, EnemyKind::Goomba),
        spawn(6, 2, EnemyKind::RedKoopaWinged),
        spawn(9, 4, EnemyKind::WaveGoomba),
    ];
    Level::new(w, h, tiles, coins, enemies, (2, 2), (11, 4), theme).unwrap()
}

#[test]
fn generated_style_levels_round_trip() {
    for theme in [Theme::Overground, Theme::Underground, Theme::Castle] {
        let l = generated_style(theme);
        let text = print(&l);
        assert_eq!(parse(text.as_bytes(), "printed").unwrap(), l, "{text}");
    }
    assert_eq!(
        print(&generated_style(Theme::Underground)),
        "------------\n\
         ------------\n\
         --M-QQQ-----\n\
         --------T>--\n\
         ---g----[]--\n\
         XXXXXXXXXXXX\n\
         ;theme underground\n\
         ;coins 4 2 2\n\
         ;coins 5 2 9\n\
         ;creature 1 5 g\n\
         ;creature 6 2 R\n\
         ;creature 9 4 w\n"
    );
}

#[test]
fn what_print_cannot_express_reads_back_as_inferred() {
    let (w, h) = (3, 3);
    let mut tiles = vec![Tile::Empty; w * h];
    for x in 0..w {
        tiles[x * h + 2] = Tile::Ground;
    }
    tiles[h + 1] = Tile::Brick;
    let goomba = vec![spawn(1, 0, EnemyKind::Goomba)];
    let inferred = ((0, 1), (2, 1));
    // A start or an exit on a brick, on a goomba, outside the map; an exit on the start.
    for ((start, exit), back) in [
        (((1, 1), (2, 1)), inferred),
        (((1, 0), (2, 1)), inferred),
        (((-3, 0), (2, 1)), inferred),
        (((0, 1), (1, 1)), inferred),
        (((0, 1), (1, 0)), inferred),
        (((0, 1), (2, 9)), inferred),
        (((0, 0), (0, 0)), ((0, 0), (2, 1))),
    ] {
        let l = Level::new(
            w,
            h,
            tiles.clone(),
            vec![],
            goomba.clone(),
            start,
            exit,
            Theme::Overground,
        )
        .unwrap();
        let l = parse(print(&l).as_bytes(), "printed").unwrap();
        assert_eq!((l.start(), l.exit()), back);
    }
    // Two flower pipe tops side by side read back as one pipe.
    let tiles = vec![Tile::PipeTopLeft; 2];
    let flowers = vec![
        spawn(0, 0, EnemyKind::Flower),
        spawn(1, 0, EnemyKind::Flower),
    ];
    let l = Level::new(
        2,
        1,
        tiles,
        vec![],
        flowers,
        (0, -1),
        (1, 0),
        Theme::Overground,
    )
    .unwrap();
    assert_eq!(print(&l), "TT\n");
    assert_eq!(level("TT").enemies().len(), 1);
}

/// A map over the legend, maybe some `;` lines, and now and then one flaw put anywhere.
fn legend_text() -> impl Strategy<Value = String> {
    let cell = prop_oneof![
        20 => "[-XX#%|*Bb?@Q!12DSCULotT<>\\[\\]MFgEGkKrRyYw]",
        6 => Just("-".to_owned()),
        3 => Just("\n".to_owned()),
        1 => Just("\r\n".to_owned()),
    ];
    let map = prop::collection::vec(cell, 0..100).prop_map(|v| v.concat());
    let note = concat!(
        "(;theme (castle|underground|lava)|;coins [0-4] [0-4] [0-9]{1,3}",
        "|;(theme|coins)( [0-9]{1,3}){0,4}|;x|)\r?\n"
    );
    let notes = prop::collection::vec(note, 0..3).prop_map(|v| v.concat());
    let flaw = prop::option::weighted(0.3, (any::<prop::sample::Index>(), "[\r\t x\u{0}é;]|\n-"));
    (map, notes, flaw).prop_map(|(map, notes, flaw)| {
        let mut text = format!("{map}\n{notes}");
        if let Some((at, bad)) = flaw {
            // Map and notes are ASCII, so any index is a char boundary.
            text.insert_str(at.index(text.len() + 1), &bad);
        }
        text
    })
}

fn assert_well_placed(bytes: &[u8], e: &mario_pca::engine::LevelTextError) {
    let lines: Vec<&[u8]> = bytes.split(|&b| b == b'\n').collect();
    assert!(e.line >= 1 && e.line <= lines.len(), "{e}");
    assert!(
        e.column >= 1 && e.column <= lines[e.line - 1].len() + 1,
        "{e}"
    );
}

proptest! {
    #[test]
    fn arbitrary_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..300)) {
        if let Err(e) = parse(&bytes, "fuzz") {
            assert_well_placed(&bytes, &e);
        }
    }

    #[test]
    fn legend_text_parses_and_round_trips_or_errs_in_place(text in legend_text()) {
        match parse(text.as_bytes(), "fuzz") {
            Ok(l) => prop_assert_eq!(parse(print(&l).as_bytes(), "printed").unwrap(), l),
            Err(e) => assert_well_placed(text.as_bytes(), &e),
        }
    }

    /// Levels whose start and exit sit in free cells and whose flower pipes are not side by
    /// side print and read back unchanged.
    #[test]
    fn expressible_levels_round_trip(
        w in 1..12usize,
        h in 1..8usize,
        cells in prop::collection::vec((0..40usize, 0..30usize, 2..=255u8), 96),
        marks in (any::<prop::sample::Index>(), any::<prop::sample::Index>()),
        theme in prop::sample::select(vec![Theme::Overground, Theme::Underground, Theme::Castle]),
    ) {
        let l = expressible_level(w, h, &cells, marks, theme);
        prop_assume!(l.is_some());
        let l = l.unwrap();
        let text = print(&l);
        prop_assert_eq!(parse(text.as_bytes(), "printed").unwrap(), l, "{}", text);
    }
}

/// A w×h level from random picks per cell (tile, creature, coin count): about half the
/// cells empty, some of those holding a creature, flowers on some pipe tops, and two free
/// cells picked by `marks` for the start and the exit. None for a one-cell map.
fn expressible_level(
    w: usize,
    h: usize,
    cells: &[(usize, usize, u8)],
    marks: (prop::sample::Index, prop::sample::Index),
    theme: Theme,
) -> Option<Level> {
    let n = w * h;
    if n < 2 {
        return None;
    }
    let start = marks.0.index(n);
    let exit = (start + 1 + marks.1.index(n - 1)) % n;
    let cell = |i: usize| ((i / h) as i32, (i % h) as i32);
    let mut tiles = vec![Tile::Empty; n];
    let (mut coins, mut enemies) = (vec![], vec![]);
    for (i, &(t, creature, count)) in cells.iter().take(n).enumerate() {
        if i == start || i == exit {
            continue;
        }
        let (x, y) = cell(i);
        tiles[i] = ALL_TILES[t.saturating_sub(18)];
        let walker = EnemyKind::ALL
            .get(creature)
            .filter(|&&k| k != EnemyKind::Flower);
        let flower_beside = enemies.iter().any(|e: &EnemySpawn| {
            e.kind == EnemyKind::Flower && [(e.x + 1, e.y), (e.x, e.y + 1)].contains(&(x, y))
        });
        match (tiles[i], walker) {
            // In an empty cell a letter, inside a tile a `;creature` line.
            (_, Some(&kind)) => enemies.push(spawn(x, y, kind)),
            (Tile::PipeTopLeft, _) if creature % 2 == 0 && !flower_beside => {
                enemies.push(spawn(x, y, EnemyKind::Flower));
            }
            (Tile::QuestionCoins, _) => coins.push(BlockCoins { x, y, coins: count }),
            _ => {}
        }
    }
    Some(Level::new(w, h, tiles, coins, enemies, cell(start), cell(exit), theme).unwrap())
}
