//! The pictures the world view draws at 2× and above: every tile and sprite as small
//! pixel art, in two sizes, one character a pixel. `coarse` has a pixel per 4 px of
//! the world (a tile is 4×4; drawn as it is at 2×), `fine` a pixel per 2 px (a tile is
//! 8×8; sampled at 3× and above). Pictures face right; `.` is see-through (sky, for a
//! tile). The letters are colours, resolved by [`Paint`]. Statics, so that a picture
//! has one address (the world view caches tiles by it).

use ratatui::style::Color;

use crate::app::theme::{Palette, colors};

/// A picture in its two sizes.
pub struct Picture {
    pub coarse: &'static [&'static [u8]],
    pub fine: &'static [&'static [u8]],
}

impl Picture {
    /// The rows to sample at `scale`: drawn pixel for pixel at 2×, from the fine
    /// picture above.
    pub fn rows(&self, scale: i32) -> &'static [&'static [u8]] {
        if scale <= 2 { self.coarse } else { self.fine }
    }
}

/// What the letters mean where a picture is drawn: the level's palette, and the colours
/// that change with the sprite (Mario's mode, a shell's or a mushroom's kind).
#[derive(Copy, Clone)]
pub struct Paint<'a> {
    pub pal: &'a Palette,
    pub hat: Color,
    pub suit: Color,
    /// `V`: a koopa's or a shell's colour.
    pub shell: Color,
    /// `M`: a mushroom's cap.
    pub cap: Color,
}

impl<'a> Paint<'a> {
    pub fn new(pal: &'a Palette) -> Paint<'a> {
        Paint {
            pal,
            hat: colors::MARIO_RED,
            suit: colors::MARIO_BLUE,
            shell: colors::KOOPA_GREEN,
            cap: colors::MUSHROOM,
        }
    }

    /// The colour of a letter; `None` for see-through.
    pub fn color(&self, key: u8) -> Option<Color> {
        use colors::*;
        let p = self.pal;
        Some(match key {
            b'G' => p.ground,
            b'R' => p.ground_rim,
            b'g' => p.grass,
            b'B' => p.brick,
            b'b' => p.brick_light,
            b'K' => p.block,
            b'k' => p.block_light,
            b'X' => SHADOW,
            b'Q' => QUESTION,
            b'q' => QUESTION_MARK,
            b'w' => QUESTION_SHADE,
            b'U' => USED,
            b'u' => USED_SHADE,
            b'C' => COIN,
            b'c' => COIN_SHINE,
            b'P' => PIPE,
            b'p' => PIPE_LIGHT,
            b'd' => PIPE_DARK,
            b'L' => PLATFORM,
            b'l' => PLATFORM_BACK,
            b'N' => CANNON,
            b'n' => CANNON_LIGHT,
            b'e' => CANNON_NECK,
            b'h' => self.hat,
            b's' => self.suit,
            b'f' => MARIO_SKIN,
            b'a' => MARIO_HAIR,
            b'T' => GOOMBA,
            b't' => GOOMBA_FEET,
            b'j' => MUSHROOM_STEM,
            b'W' => WING,
            b'x' => BULLET,
            b'V' => self.shell,
            b'y' => KOOPA_SKIN,
            b'S' => SPIKY,
            b'z' => SPIKES,
            b'F' => FLOWER_HEAD,
            b'i' => FLOWER_LIPS,
            b'm' => FLOWER_STEM,
            b'O' => FIREBALL,
            b'M' => self.cap,
            b'E' => FIRE_FLOWER,
            _ => return None,
        })
    }
}

// Tiles. Ground is drawn from its neighbours (`GROUND` is its inside).

pub static GROUND: Picture = Picture {
    coarse: &[b"GGGG", b"GRGG", b"GGGG", b"GGGR"],
    fine: &[
        b"GGGGGGGG",
        b"GGRGGGGG",
        b"GGGGGGRG",
        b"GGGGGGGG",
        b"GGGGRGGG",
        b"GRGGGGGG",
        b"GGGGGGGG",
        b"GGGGGRGG",
    ],
};

pub static BLOCK: Picture = Picture {
    coarse: &[b"kkkX", b"kKKX", b"kKKX", b"XXXX"],
    fine: &[
        b"kkkkkkkX",
        b"kkKKKKKX",
        b"kKkKKKKX",
        b"kKKKKKKX",
        b"kKKKKKKX",
        b"kKKKKkKX",
        b"kKKKKKXX",
        b"XXXXXXXX",
    ],
};

pub static BRICK: Picture = Picture {
    coarse: &[b"BBbB", b"bbbb", b"bBBB", b"bbbb"],
    fine: &[
        b"BBBBbBBB",
        b"BBBBbBBB",
        b"BBBBbBBB",
        b"bbbbbbbb",
        b"bBBBBBBB",
        b"bBBBBBBB",
        b"bBBBBBBB",
        b"bbbbbbbb",
    ],
};

pub static QUESTION: Picture = Picture {
    coarse: &[b"QqqQ", b"QQqw", b"QqQw", b"wwww"],
    fine: &[
        b"QQQQQQQw",
        b"QQqqqQQw",
        b"QqQQQqQw",
        b"QQQQqQQw",
        b"QQQqQQQw",
        b"QQQQQQQw",
        b"QQQqQQQw",
        b"wwwwwwww",
    ],
};

pub static USED: Picture = Picture {
    coarse: &[b"UUUu", b"UuUu", b"UUUu", b"uuuu"],
    fine: &[
        b"UUUUUUUu",
        b"UuUUUUuu",
        b"UUUUUUUu",
        b"UUUUUUUu",
        b"UUUUUUUu",
        b"UUUUUUUu",
        b"UuUUUUuu",
        b"uuuuuuuu",
    ],
};

pub static COIN: Picture = Picture {
    coarse: &[b".CC.", b".cC.", b".cC.", b".CC."],
    fine: &[
        b"...CC...",
        b"..CCCC..",
        b".CcCCCC.",
        b".CcCCCC.",
        b".CcCCCC.",
        b".CcCCCC.",
        b"..CCCC..",
        b"...CC...",
    ],
};

pub static PLATFORM: Picture = Picture {
    coarse: &[b"LLLL", b"llll", b"....", b"...."],
    fine: &[
        b"LLLLLLLL",
        b"LLLLLLLL",
        b"llllllll",
        b"........",
        b"........",
        b"........",
        b"........",
        b"........",
    ],
};

pub static PLATFORM_BACK: Picture = Picture {
    coarse: &[b".ll.", b".ll.", b".ll.", b".ll."],
    fine: &[
        b"..llll..",
        b"..llll..",
        b"..llll..",
        b"..llll..",
        b"..llll..",
        b"..llll..",
        b"..llll..",
        b"..llll..",
    ],
};

pub static CANNON_HEAD: Picture = Picture {
    coarse: &[b"NNNN", b"NnnN", b"NnnN", b"NNNN"],
    fine: &[
        b"NNNNNNNN",
        b"NnnnnnnN",
        b"NnNNNNnN",
        b"NnNnnNnN",
        b"NnNnnNnN",
        b"NnNNNNnN",
        b"NnnnnnnN",
        b"NNNNNNNN",
    ],
};

pub static CANNON_NECK: Picture = Picture {
    coarse: &[b"eNNe", b"eNNe", b"eNNe", b"eNNe"],
    fine: &[
        b"eeNnNNee",
        b"eeNnNNee",
        b"eeNnNNee",
        b"eeNnNNee",
        b"eeNnNNee",
        b"eeNnNNee",
        b"eeNnNNee",
        b"eeNnNNee",
    ],
};

pub static PIPE_TOP_LEFT: Picture = Picture {
    coarse: &[b"dddd", b"dpPP", b"dpPP", b"dddd"],
    fine: &[
        b"dddddddd",
        b"dpppPPPP",
        b"dpppPPPP",
        b"dpppPPPP",
        b"dpppPPPP",
        b"dpppPPPP",
        b"dddddddd",
        b".dppPPPP",
    ],
};

pub static PIPE_TOP_RIGHT: Picture = Picture {
    coarse: &[b"dddd", b"PPdd", b"PPdd", b"dddd"],
    fine: &[
        b"dddddddd",
        b"PPPPdPdd",
        b"PPPPdPdd",
        b"PPPPdPdd",
        b"PPPPdPdd",
        b"PPPPdPdd",
        b"dddddddd",
        b"PPPdPdd.",
    ],
};

pub static PIPE_LEFT: Picture = Picture {
    coarse: &[b"dpPP", b"dpPP", b"dpPP", b"dpPP"],
    fine: &[
        b".dppPPPP",
        b".dppPPPP",
        b".dppPPPP",
        b".dppPPPP",
        b".dppPPPP",
        b".dppPPPP",
        b".dppPPPP",
        b".dppPPPP",
    ],
};

pub static PIPE_RIGHT: Picture = Picture {
    coarse: &[b"PPdd", b"PPdd", b"PPdd", b"PPdd"],
    fine: &[
        b"PPPdPdd.",
        b"PPPdPdd.",
        b"PPPdPdd.",
        b"PPPdPdd.",
        b"PPPdPdd.",
        b"PPPdPdd.",
        b"PPPdPdd.",
        b"PPPdPdd.",
    ],
};

// Mario, facing right: `h` hat and shirt, `s` overalls (their colours change with fire).

pub static MARIO_SMALL: Picture = Picture {
    coarse: &[b".hhh", b"aff.", b"hssh", b"a..a"],
    fine: &[
        b"..hhhh..",
        b".hhhhhhh",
        b".aaffaf.",
        b"aafaffff",
        b"..fffff.",
        b".hsshsh.",
        b".ssssss.",
        b".aa..aa.",
    ],
};

pub static MARIO_LARGE: Picture = Picture {
    coarse: &[
        b".hhh", b"aff.", b".ff.", b"hshh", b"fssf", b".ss.", b"s..s", b"a..a",
    ],
    fine: &[
        b"..hhhh..",
        b".hhhhhhh",
        b".aaffaf.",
        b"aafaffff",
        b"aaffffff",
        b"..fffff.",
        b"..hhsh..",
        b".hhhshhh",
        b"hhhsshhh",
        b"ffhsshff",
        b"ffssssff",
        b"..ssss..",
        b".sss.ss.",
        b".ss..ss.",
        b".aa..aa.",
        b"aaa..aaa",
    ],
};

/// Large Mario ducking: as tall as small Mario.
pub static MARIO_DUCKING: Picture = Picture {
    coarse: &[b".hhh", b"aff.", b"fssf", b"aa.a"],
    fine: &[
        b"..hhhh..",
        b".hhhhhhh",
        b".aaffaf.",
        b"hhffffhh",
        b"hhsssshh",
        b"ffssssff",
        b".ssssss.",
        b"aaa..aaa",
    ],
};

// Creatures and items, facing right.

pub static GOOMBA: Picture = Picture {
    coarse: &[b".TT.", b"TWWT", b"TTTT", b"t..t"],
    fine: &[
        b"..TTTT..",
        b".TTTTTT.",
        b"TxWTTWxT",
        b"TWxTTxWT",
        b"TTTTTTTT",
        b"..jjjj..",
        b".tjjjjt.",
        b"ttt..ttt",
    ],
};

pub static KOOPA: Picture = Picture {
    coarse: &[b"..yy", b"..yy", b".VVy", b"VWV.", b"VVV.", b".y.y"],
    fine: &[
        b".....yy.",
        b"....yyyy",
        b"....yxyy",
        b"....yyyy",
        b"..VVV.yy",
        b".VWVWVyy",
        b"VVVVVVy.",
        b"VWVWVWV.",
        b"VVVVVVV.",
        b".WWWWWW.",
        b"..yy.yy.",
        b".yyy.yyy",
    ],
};

pub static SPIKY: Picture = Picture {
    coarse: &[b".zz.", b"zSSz", b"SSSy", b"y..y"],
    fine: &[
        b"z..z..z.",
        b".zSSzSz.",
        b"zSSSSSSz",
        b".SSSSSS.",
        b"zSSSSSSz",
        b".SSSSSSy",
        b"..SSSSyy",
        b".yy..yy.",
    ],
};

pub static FLOWER: Picture = Picture {
    coarse: &[b".FF.", b"FFiF", b"iiii", b".FF.", b"mmmm", b".mm."],
    fine: &[
        b"..FFFF..",
        b".FiFFiF.",
        b"FFFFFFFF",
        b"FiFFFFiF",
        b"FiiiiiiF",
        b".FiiiiF.",
        b"..FFFF..",
        b"...mm...",
        b"mm.mm.mm",
        b".mmmmmm.",
        b"...mm...",
        b"...mm...",
    ],
};

pub static SHELL: Picture = Picture {
    coarse: &[b".VV.", b"VWWV", b"WWWW", b".yy."],
    fine: &[
        b"..VVVV..",
        b".VWVVWV.",
        b"VVVWWVVV",
        b"VWVVVVWV",
        b"VVVVVVVV",
        b"WWWWWWWW",
        b".yyyyyy.",
        b"..yyyy..",
    ],
};

pub static BULLET_BILL: Picture = Picture {
    coarse: &[b".xx.", b"nxWx", b"nxxx", b".xx."],
    fine: &[
        b"...xxxx.",
        b"n.xxxxxx",
        b"nxxxWWxx",
        b"nxxxWxxx",
        b"nxxxxxxx",
        b"nxxnnxxx",
        b"n.xxxxxx",
        b"...xxxx.",
    ],
};

pub static FIREBALL: Picture = Picture {
    coarse: &[b"OO", b"OO"],
    fine: &[b".OO.", b"OCOO", b"OOCO", b".OO."],
};

pub static MUSHROOM: Picture = Picture {
    coarse: &[b".MM.", b"MWWM", b".jj.", b".jj."],
    fine: &[
        b"..MMMM..",
        b".MWMMWM.",
        b"MWWMMWWM",
        b"MMMMMMMM",
        b".jjjjjj.",
        b".jxjjxj.",
        b".jjjjjj.",
        b"..jjjj..",
    ],
};

pub static FIRE_FLOWER: Picture = Picture {
    coarse: &[b".EE.", b"ECCE", b".mm.", b"mmmm"],
    fine: &[
        b".EEEEEE.",
        b"ECCCCCCE",
        b"ECCWWCCE",
        b".EEEEEE.",
        b"...mm...",
        b"m..mm..m",
        b"mm.mm.mm",
        b".mmmmmm.",
    ],
};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::theme::palette;
    use crate::engine::Theme;

    const ALL: [&Picture; 26] = [
        &GROUND,
        &BLOCK,
        &BRICK,
        &QUESTION,
        &USED,
        &COIN,
        &PLATFORM,
        &PLATFORM_BACK,
        &CANNON_HEAD,
        &CANNON_NECK,
        &PIPE_TOP_LEFT,
        &PIPE_TOP_RIGHT,
        &PIPE_LEFT,
        &PIPE_RIGHT,
        &MARIO_SMALL,
        &MARIO_LARGE,
        &MARIO_DUCKING,
        &GOOMBA,
        &KOOPA,
        &SPIKY,
        &FLOWER,
        &SHELL,
        &BULLET_BILL,
        &FIREBALL,
        &MUSHROOM,
        &FIRE_FLOWER,
    ];

    /// Every picture is a rectangle, its fine size twice its coarse size, and every
    /// letter in it is a colour.
    #[test]
    fn pictures_are_rectangles_of_known_colours_in_both_sizes() {
        let pal = palette(Theme::Overground);
        let paint = Paint::new(&pal);
        for (i, p) in ALL.iter().enumerate() {
            for rows in [p.coarse, p.fine] {
                assert!(rows.iter().all(|r| r.len() == rows[0].len()), "picture {i}");
                for &key in rows.iter().flat_map(|r| r.iter()) {
                    assert!(
                        key == b'.' || paint.color(key).is_some(),
                        "picture {i}: letter {}",
                        key as char
                    );
                }
            }
            assert_eq!(p.fine.len(), 2 * p.coarse.len(), "picture {i}");
            assert_eq!(p.fine[0].len(), 2 * p.coarse[0].len(), "picture {i}");
        }
    }
}
