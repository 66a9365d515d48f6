//! `cargo run --example check -- FILE…`: run each DAVE-ML file's static shots and print the
//! worst output error as a fraction of its tolerance.

fn main() {
    for path in std::env::args().skip(1) {
        match skyward_daveml::check_file(&path) {
            Err(e) => println!("{e}"),
            Ok(report) => {
                for shot in &report.shots {
                    let w = shot.worst();
                    let wi = shot.worst_internal();
                    println!(
                        "{path}: {:40} {} worst {:?} internal worst {:?}",
                        shot.name,
                        if shot.passed() { "pass" } else { "FAIL" },
                        w.map(|w| (&w.signal, w.expected, w.actual, w.fraction_of_tolerance())),
                        wi.map(|w| (&w.signal, w.expected, w.actual, w.fraction_of_tolerance())),
                    );
                }
            }
        }
    }
}
