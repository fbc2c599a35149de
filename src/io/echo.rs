//! Quoting input content in error messages: cut to a readable length, control characters
//! escaped, so an error about a 200 000-character line or a binary file stays one short
//! line on the terminal.
//!
//! ```
//! use outliner::io::echo::echo;
//! assert_eq!(echo("1.5 abc"), "1.5 abc");
//! assert_eq!(echo("a\u{1b}[2Jb\tc"), "a\\u{1b}[2Jb\\tc");
//! let long = "7".repeat(1000);
//! assert_eq!(echo(&long).chars().count(), MAX_CHARS + 1);
//! assert!(echo(&long).ends_with('…'));
//! # use outliner::io::echo::MAX_CHARS;
//! ```

/// The most characters of content an echo keeps (before the `…` that marks a cut).
pub const MAX_CHARS: usize = 80;

/// `text` for an error message: control characters (and other invisible ones) escaped as
/// Rust writes them (`\t`, `\u{1b}`), cut after [`MAX_CHARS`] characters with `…`.
///
/// ```
/// use outliner::io::echo::echo;
/// assert_eq!(echo("x\0y"), "x\\0y");
/// assert_eq!(echo("\r\n"), "\\r\\n");
/// assert_eq!(echo("Ω ok"), "Ω ok");
/// ```
pub fn echo(text: &str) -> String {
    let mut out = String::new();
    for (count, c) in text.chars().enumerate() {
        if count == MAX_CHARS {
            out.push('…');
            break;
        }
        push_visible(&mut out, c);
    }
    out
}

/// The longest message line [`terminal_line`] keeps, in characters.
pub const MAX_LINE_CHARS: usize = 300;

/// A whole message as one line for standard error: every control character escaped (a
/// path named on the command line may hold any of them, a newline too), and a line longer
/// than [`MAX_LINE_CHARS`] cut in the middle with `…`, keeping its start (which file) and
/// its end (what was wrong).
///
/// ```
/// use outliner::io::echo::{MAX_LINE_CHARS, terminal_line};
/// assert_eq!(terminal_line("a\u{1b}[31m.txt: empty"), "a\\u{1b}[31m.txt: empty");
/// let long = format!("{}.txt: the input is empty", "a".repeat(5000));
/// let line = terminal_line(&long);
/// assert_eq!(line.chars().count(), MAX_LINE_CHARS);
/// assert!(line.starts_with("aaa") && line.ends_with(".txt: the input is empty"));
/// ```
pub fn terminal_line(message: &str) -> String {
    let mut visible = String::new();
    for c in message.chars() {
        push_visible(&mut visible, c);
    }
    let count = visible.chars().count();
    if count <= MAX_LINE_CHARS {
        return visible;
    }
    let head = MAX_LINE_CHARS / 2;
    let tail = MAX_LINE_CHARS - head - 1;
    let mut out: String = visible.chars().take(head).collect();
    out.push('…');
    out.extend(visible.chars().skip(count - tail));
    out
}

/// Pushes `c`, escaped as Rust writes it (`\t`, `\u{1b}`) when it is a control character
/// or an invisible one.
fn push_visible(out: &mut String, c: char) {
    if c.is_control() || matches!(c, '\u{200b}'..='\u{200f}' | '\u{2028}'..='\u{202e}') {
        out.extend(c.escape_debug());
    } else {
        out.push(c);
    }
}
