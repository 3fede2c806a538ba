//! A frame of the app as SVG, from the same `Buffer` the terminal is sent, so that the
//! pictures in the documentation are the app's own drawing. Block characters (the
//! world's half-blocks, the quadrants of its tiles, bars) become rectangles, so they
//! look right in a browser whatever its fonts; other characters become text.

use std::fmt::Write;

use ratatui::buffer::{Buffer, Cell};
use ratatui::style::{Color, Modifier};

/// A cell's size in the picture, in SVG pixels: about a terminal cell's 1:2.
pub const CELL_WIDTH: u32 = 9;
pub const CELL_HEIGHT: u32 = 18;
/// Where a terminal draws no colour of its own.
const DEFAULT_BG: &str = "#101018";
const DEFAULT_FG: &str = "#d8d8d8";

/// Which quarters of a cell a block character fills with its foreground (bits: 1 top
/// left, 2 top right, 4 bottom left, 8 bottom right); `None` for other characters.
fn quarters(symbol: &str) -> Option<u8> {
    Some(match symbol {
        " " => 0,
        "▘" => 1,
        "▝" => 2,
        "▀" => 3,
        "▖" => 4,
        "▌" => 5,
        "▞" => 6,
        "▛" => 7,
        "▗" => 8,
        "▚" => 9,
        "▐" => 10,
        "▜" => 11,
        "▄" => 12,
        "▙" => 13,
        "▟" => 14,
        "█" => 15,
        _ => return None,
    })
}

/// `#rrggbb` of a colour; `default` for the terminal's own.
pub fn hex(color: Color, default: &str) -> String {
    let (r, g, b) = match color {
        Color::Reset => return default.to_string(),
        Color::Rgb(r, g, b) => (r, g, b),
        Color::Indexed(i) => indexed(i),
        Color::Black => (0, 0, 0),
        Color::Red => (205, 49, 49),
        Color::Green => (13, 188, 121),
        Color::Yellow => (229, 229, 16),
        Color::Blue => (36, 114, 200),
        Color::Magenta => (188, 63, 188),
        Color::Cyan => (17, 168, 205),
        Color::Gray => (204, 204, 204),
        Color::DarkGray => (102, 102, 102),
        Color::LightRed => (241, 76, 76),
        Color::LightGreen => (35, 209, 139),
        Color::LightYellow => (245, 245, 67),
        Color::LightBlue => (59, 142, 234),
        Color::LightMagenta => (214, 112, 214),
        Color::LightCyan => (41, 184, 219),
        Color::White => (255, 255, 255),
    };
    format!("#{r:02x}{g:02x}{b:02x}")
}

/// The xterm 256-colour palette: 16 system colours, a 6×6×6 cube, 24 greys.
fn indexed(i: u8) -> (u8, u8, u8) {
    const SYSTEM: [(u8, u8, u8); 16] = [
        (0, 0, 0),
        (205, 0, 0),
        (0, 205, 0),
        (205, 205, 0),
        (0, 0, 238),
        (205, 0, 205),
        (0, 205, 205),
        (229, 229, 229),
        (127, 127, 127),
        (255, 0, 0),
        (0, 255, 0),
        (255, 255, 0),
        (92, 92, 255),
        (255, 0, 255),
        (0, 255, 255),
        (255, 255, 255),
    ];
    match i {
        0..=15 => SYSTEM[i as usize],
        16..=231 => {
            let level = |v: u8| if v == 0 { 0 } else { 55 + 40 * v };
            let v = i - 16;
            (level(v / 36), level(v / 6 % 6), level(v % 6))
        }
        _ => {
            let g = 8 + 10 * (i - 232);
            (g, g, g)
        }
    }
}

/// The cell's foreground and background, swapped if it is drawn reversed.
fn colors(cell: &Cell) -> (String, String) {
    let (fg, bg) = (hex(cell.fg, DEFAULT_FG), hex(cell.bg, DEFAULT_BG));
    if cell.modifier.contains(Modifier::REVERSED) {
        (bg, fg)
    } else {
        (fg, bg)
    }
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The whole buffer as an SVG picture.
pub fn buffer_svg(buf: &Buffer) -> String {
    let (cols, rows) = (buf.area.width as usize, buf.area.height as usize);
    let (cw, ch) = (CELL_WIDTH as usize, CELL_HEIGHT as usize);
    // Every cell as four quarters of colour, then text over them.
    let mut fill = vec![String::new(); 4 * cols * rows];
    let mut texts = String::new();
    for y in 0..rows {
        let mut x = 0;
        while x < cols {
            let cell = &buf[(buf.area.x + x as u16, buf.area.y + y as u16)];
            let (fg, bg) = colors(cell);
            let bits = quarters(cell.symbol()).unwrap_or(0);
            for q in 0..4 {
                let at = (2 * y + q / 2) * 2 * cols + 2 * x + q % 2;
                fill[at] = if bits & (1 << q) != 0 {
                    fg.clone()
                } else {
                    bg.clone()
                };
            }
            if quarters(cell.symbol()).is_some() || cell.symbol().is_empty() {
                x += 1;
                continue;
            }
            // A run of text cells in the same style, one element.
            let start = x;
            let mut run = String::new();
            while x < cols {
                let c = &buf[(buf.area.x + x as u16, buf.area.y + y as u16)];
                if quarters(c.symbol()).is_some()
                    || colors(c).0 != fg
                    || c.modifier != cell.modifier
                {
                    break;
                }
                if x > start {
                    let (_, bg) = colors(c);
                    for q in 0..4 {
                        fill[(2 * y + q / 2) * 2 * cols + 2 * x + q % 2] = bg.clone();
                    }
                }
                run.push_str(c.symbol());
                x += 1;
            }
            let bold = if cell.modifier.contains(Modifier::BOLD) {
                " font-weight=\"bold\""
            } else {
                ""
            };
            let _ = writeln!(
                texts,
                "<text x=\"{}\" y=\"{}\" fill=\"{fg}\" textLength=\"{}\"{bold}>{}</text>",
                start * cw,
                y * ch + ch * 3 / 4,
                (x - start) * cw,
                escape(&run)
            );
        }
    }
    let (width, height) = (cols * cw, rows * ch);
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" \
         viewBox=\"0 0 {width} {height}\">\n<rect width=\"{width}\" height=\"{height}\" \
         fill=\"{DEFAULT_BG}\"/>\n<g shape-rendering=\"crispEdges\">\n"
    );
    // Quarters of one colour side by side are one rectangle.
    let (qw, qh) = (cw as f32 / 2.0, ch / 2);
    for qy in 0..2 * rows {
        let row = &fill[qy * 2 * cols..(qy + 1) * 2 * cols];
        let mut qx = 0;
        while qx < row.len() {
            let end = (qx..row.len())
                .find(|&i| row[i] != row[qx])
                .unwrap_or(row.len());
            if row[qx] != DEFAULT_BG {
                let _ = writeln!(
                    svg,
                    "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{qh}\" fill=\"{}\"/>",
                    qx as f32 * qw,
                    qy * qh,
                    (end - qx) as f32 * qw,
                    row[qx]
                );
            }
            qx = end;
        }
    }
    svg.push_str("</g>\n<g font-family=\"DejaVu Sans Mono, Menlo, Consolas, monospace\" ");
    let _ = writeln!(
        svg,
        "font-size=\"{}\" lengthAdjust=\"spacingAndGlyphs\" xml:space=\"preserve\">",
        ch * 13 / 18
    );
    svg.push_str(&texts);
    svg.push_str("</g>\n</svg>\n");
    svg
}

#[cfg(test)]
mod tests {
    use super::*;
    use ratatui::layout::Rect;

    #[test]
    fn half_blocks_are_rectangles_and_text_is_text() {
        let mut buf = Buffer::empty(Rect::new(0, 0, 4, 2));
        buf[(0, 0)]
            .set_char('▀')
            .set_fg(Color::Rgb(255, 0, 0))
            .set_bg(Color::Rgb(0, 0, 255));
        buf.set_string(1, 1, "a<b", ratatui::style::Style::new().fg(Color::Green));
        let svg = buffer_svg(&buf);
        assert!(svg.starts_with("<svg "), "{svg}");
        assert!(svg.contains("width=\"36\" height=\"36\""), "{svg}");
        // The upper half red, the lower blue, each half a cell tall (and a whole one wide).
        assert!(
            svg.contains("<rect x=\"0\" y=\"0\" width=\"9\" height=\"9\" fill=\"#ff0000\"/>"),
            "{svg}"
        );
        assert!(
            svg.contains("<rect x=\"0\" y=\"9\" width=\"9\" height=\"9\" fill=\"#0000ff\"/>"),
            "{svg}"
        );
        // The text in one run, escaped, three cells long.
        assert!(
            svg.contains("<text x=\"9\" y=\"31\" fill=\"#0dbc79\" textLength=\"27\">a&lt;b</text>"),
            "{svg}"
        );
        assert!(svg.trim_end().ends_with("</svg>"));
    }

    #[test]
    fn palette_colours_become_rgb() {
        assert_eq!(hex(Color::Indexed(16), "x"), "#000000");
        assert_eq!(hex(Color::Indexed(196), "x"), "#ff0000");
        assert_eq!(hex(Color::Indexed(232), "x"), "#080808");
        assert_eq!(hex(Color::Reset, "#123456"), "#123456");
    }
}
