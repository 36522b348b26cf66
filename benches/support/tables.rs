//! What the benches share in writing their tables: figures rounded for reading, and a table
//! kept in a file when the bench is asked to (`-- --md FILE`).

/// Nanoseconds as the tables print them: one decimal below 100, none from there.
#[allow(dead_code)] // not every bench that includes this file rounds with it
pub fn ns(x: f64) -> String {
    if x >= 100.0 {
        format!("{x:.0}")
    } else {
        format!("{x:.1}")
    }
}

/// Prints `table` and, if `flag FILE` is among the arguments, writes it to `FILE` under a
/// header naming the `command` that wrote it and what the figures are (`about`).
pub fn keep(flag: &str, command: &str, about: &str, table: &str) {
    println!("\n{table}");
    let mut args = std::env::args().skip_while(|a| a != flag);
    if let Some(path) = args.nth(1) {
        let header = format!("<!-- Written by `{command}`{about}. -->");
        std::fs::write(&path, format!("{header}\n\n{table}")).expect("the table is written");
    }
}
