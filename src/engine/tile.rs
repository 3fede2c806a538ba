//! Map tiles and how they behave when something runs into them.
//!
//! The original engine keeps 256 byte tile ids whose graphics and behaviour come from a
//! resource table; only a couple of dozen of them matter for play. Here each distinct
//! behaviour is one variant, and the edge graphics of ground are left to the renderer.

/// One 16×16 px cell of the level map.
#[repr(u8)]
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub enum Tile {
    #[default]
    Empty,
    /// Solid ground (`X`).
    Ground,
    /// Ground at an inside corner of the terrain (`X` too): the cell whose only open
    /// neighbour is a diagonal one. The original's "blockify" pass draws these with a
    /// corner piece that its tile table leaves without blocking bits, so they are
    /// passable; [`crate::engine::Level::new`] finds them.
    GroundCorner,
    /// Pyramid or rock block (`#`): solid, never bumped.
    Block,
    /// Top of a jump-through platform (`%`): blocks only from above.
    Platform,
    /// Body under a platform (`|`): scenery, passable.
    PlatformBack,
    /// Bullet-bill cannon barrel (`B`): solid, fires every 100 ticks.
    CannonHead,
    /// Cannon base or pole (`b`): solid.
    CannonNeck,
    /// "?" block holding a power-up (`?`, `@`).
    QuestionPowerUp,
    /// "?" block holding one coin (`Q`, `!`).
    QuestionCoin,
    /// "?" block holding several coins; the count lives in [`crate::engine::Level::block_coins`].
    QuestionCoins,
    /// Invisible block holding a coin (`2`): blocks only from below.
    HiddenCoin,
    /// Invisible block holding a 1-up (`1`): blocks only from below.
    HiddenOneUp,
    /// Spent block (`D`).
    Used,
    /// Plain brick (`S`): large Mario breaks it.
    Brick,
    /// Brick holding a coin (`C`).
    BrickCoin,
    /// Brick holding a power-up (`U`).
    BrickPowerUp,
    /// Brick holding a 1-up (`L`).
    BrickOneUp,
    /// Loose coin (`o`): collected on touch.
    Coin,
    /// Pipe top, left half (`<`).
    PipeTopLeft,
    /// Pipe top, right half (`>`).
    PipeTopRight,
    /// Pipe body, left half (`[`).
    PipeLeft,
    /// Pipe body, right half (`]`).
    PipeRight,
}

/// Behaviour bits, as in the original engine's tile table.
pub mod bits {
    /// Blocks a body moving down onto it (jump-through platforms).
    pub const BLOCK_UPPER: u8 = 1 << 0;
    /// Blocks from every side.
    pub const BLOCK_ALL: u8 = 1 << 1;
    /// Blocks a body moving up into it (hidden blocks).
    pub const BLOCK_LOWER: u8 = 1 << 2;
    /// Bumping yields a power-up rather than a coin.
    pub const SPECIAL: u8 = 1 << 3;
    /// Bumping from below yields its content and spends the block.
    pub const BUMPABLE: u8 = 1 << 4;
    /// Large Mario (or a shell) breaks it.
    pub const BREAKABLE: u8 = 1 << 5;
    /// Collected when touched.
    pub const PICKUPABLE: u8 = 1 << 6;
}

pub const ALL_TILES: [Tile; 23] = [
    Tile::Empty,
    Tile::Ground,
    Tile::GroundCorner,
    Tile::Block,
    Tile::Platform,
    Tile::PlatformBack,
    Tile::CannonHead,
    Tile::CannonNeck,
    Tile::QuestionPowerUp,
    Tile::QuestionCoin,
    Tile::QuestionCoins,
    Tile::HiddenCoin,
    Tile::HiddenOneUp,
    Tile::Used,
    Tile::Brick,
    Tile::BrickCoin,
    Tile::BrickPowerUp,
    Tile::BrickOneUp,
    Tile::Coin,
    Tile::PipeTopLeft,
    Tile::PipeTopRight,
    Tile::PipeLeft,
    Tile::PipeRight,
];

const fn behaviour_of(tile: Tile) -> u8 {
    use bits::*;
    match tile {
        Tile::Empty | Tile::PlatformBack | Tile::GroundCorner => 0,
        Tile::Ground
        | Tile::Block
        | Tile::Used
        | Tile::CannonHead
        | Tile::CannonNeck
        | Tile::PipeTopLeft
        | Tile::PipeTopRight
        | Tile::PipeLeft
        | Tile::PipeRight => BLOCK_ALL,
        Tile::Platform => BLOCK_UPPER,
        Tile::QuestionPowerUp | Tile::BrickPowerUp => BLOCK_ALL | BUMPABLE | SPECIAL,
        Tile::QuestionCoin | Tile::QuestionCoins | Tile::BrickCoin | Tile::BrickOneUp => {
            BLOCK_ALL | BUMPABLE
        }
        Tile::HiddenCoin | Tile::HiddenOneUp => BLOCK_LOWER | BUMPABLE,
        Tile::Brick => BLOCK_ALL | BREAKABLE,
        Tile::Coin => PICKUPABLE,
    }
}

const BEHAVIOUR: [u8; ALL_TILES.len()] = {
    let mut table = [0u8; ALL_TILES.len()];
    let mut i = 0;
    while i < ALL_TILES.len() {
        table[ALL_TILES[i] as usize] = behaviour_of(ALL_TILES[i]);
        i += 1;
    }
    table
};

impl Tile {
    /// The behaviour bits of [`bits`].
    #[inline(always)]
    pub fn behaviour(self) -> u8 {
        BEHAVIOUR[self as usize]
    }

    #[inline(always)]
    pub fn has(self, bit: u8) -> bool {
        self.behaviour() & bit != 0
    }

    /// Whether a body moving with vertical speed `ya` is stopped by this tile
    /// (the original `Level.isBlocking`).
    #[inline(always)]
    pub fn blocks(self, ya: f32) -> bool {
        let b = self.behaviour();
        (b & bits::BLOCK_ALL != 0)
            || (ya > 0.0 && b & bits::BLOCK_UPPER != 0)
            || (ya < 0.0 && b & bits::BLOCK_LOWER != 0)
    }

    /// The character that stands for this tile in the level text format.
    pub fn symbol(self) -> char {
        match self {
            Tile::Empty => '-',
            Tile::Ground | Tile::GroundCorner => 'X',
            Tile::Block => '#',
            Tile::Platform => '%',
            Tile::PlatformBack => '|',
            Tile::CannonHead => 'B',
            Tile::CannonNeck => 'b',
            Tile::QuestionPowerUp => '?',
            Tile::QuestionCoin | Tile::QuestionCoins => 'Q',
            Tile::HiddenCoin => '2',
            Tile::HiddenOneUp => '1',
            Tile::Used => 'D',
            Tile::Brick => 'S',
            Tile::BrickCoin => 'C',
            Tile::BrickPowerUp => 'U',
            Tile::BrickOneUp => 'L',
            Tile::Coin => 'o',
            Tile::PipeTopLeft => '<',
            Tile::PipeTopRight => '>',
            Tile::PipeLeft => '[',
            Tile::PipeRight => ']',
        }
    }

    /// Ground of either kind: what the level text writes as `X`.
    pub fn is_ground(self) -> bool {
        matches!(self, Tile::Ground | Tile::GroundCorner)
    }

    pub fn is_pipe(self) -> bool {
        matches!(
            self,
            Tile::PipeTopLeft | Tile::PipeTopRight | Tile::PipeLeft | Tile::PipeRight
        )
    }

    /// Any kind of brick (plain or holding something).
    pub fn is_brick(self) -> bool {
        matches!(
            self,
            Tile::Brick | Tile::BrickCoin | Tile::BrickPowerUp | Tile::BrickOneUp
        )
    }

    /// Any kind of visible "?" block.
    pub fn is_question(self) -> bool {
        matches!(
            self,
            Tile::QuestionPowerUp | Tile::QuestionCoin | Tile::QuestionCoins
        )
    }

    /// The scene code at zoom level 1 of the original observation (engine-facts §7):
    /// bricks and "?" −24, coin 2, solids −60, jump-through tops −62, pipes and cannons −85,
    /// hidden blocks and scenery 0.
    pub const fn scene_code_z1(self) -> i8 {
        match self {
            Tile::Empty | Tile::PlatformBack | Tile::HiddenCoin | Tile::HiddenOneUp => 0,
            Tile::Coin => 2,
            Tile::Ground | Tile::GroundCorner | Tile::Block | Tile::Used => -60,
            Tile::Platform => -62,
            Tile::PipeTopLeft
            | Tile::PipeTopRight
            | Tile::PipeLeft
            | Tile::PipeRight
            | Tile::CannonHead
            | Tile::CannonNeck => -85,
            Tile::QuestionPowerUp
            | Tile::QuestionCoin
            | Tile::QuestionCoins
            | Tile::Brick
            | Tile::BrickCoin
            | Tile::BrickPowerUp
            | Tile::BrickOneUp => -24,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_covers_every_tile_in_order() {
        for (i, t) in ALL_TILES.iter().enumerate() {
            assert_eq!(*t as usize, i);
        }
    }

    #[test]
    fn platforms_block_only_from_above_and_hidden_blocks_only_from_below() {
        assert!(Tile::Platform.blocks(1.0));
        assert!(!Tile::Platform.blocks(0.0));
        assert!(!Tile::Platform.blocks(-1.0));
        assert!(Tile::HiddenCoin.blocks(-1.0));
        assert!(!Tile::HiddenCoin.blocks(0.0));
        assert!(!Tile::HiddenCoin.blocks(1.0));
        assert!(Tile::Ground.blocks(0.0));
        assert!(!Tile::Coin.blocks(1.0));
        assert!(!Tile::PlatformBack.blocks(1.0));
        assert!(!Tile::GroundCorner.blocks(1.0));
        assert!(!Tile::GroundCorner.blocks(-1.0));
    }
}
