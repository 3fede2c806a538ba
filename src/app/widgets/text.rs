//! Text cut to fit a width, with an ellipsis where it was cut, so that a cut name or
//! number never reads as a whole one.

/// `text` if it fits in `width` columns, else its start and `…` in `width`.
pub fn ellipsize(text: &str, width: usize) -> String {
    if text.chars().count() <= width {
        return text.to_string();
    }
    let mut cut: String = text.chars().take(width.saturating_sub(1)).collect();
    if width > 0 {
        cut.push('…');
    }
    cut
}

/// `text` in lines of at most `width` columns, broken between words (a word longer
/// than a line is cut with [`ellipsize`]).
pub fn wrap_words(text: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let word = ellipsize(word, width);
        let needed = line.chars().count() + usize::from(!line.is_empty()) + word.chars().count();
        if !line.is_empty() && needed > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(&word);
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cut_text_ends_in_an_ellipsis_and_whole_text_is_untouched() {
        assert_eq!(ellipsize("expert.demo", 11), "expert.demo");
        assert_eq!(ellipsize("expert.demo", 7), "expert…");
        assert_eq!(ellipsize("abc", 0), "");
    }

    #[test]
    fn words_wrap_between_words_within_the_width() {
        assert_eq!(
            wrap_words("fitted on the built-in set, range scaling", 16),
            ["fitted on the", "built-in set,", "range scaling"]
        );
        assert_eq!(wrap_words("short", 16), ["short"]);
    }
}
