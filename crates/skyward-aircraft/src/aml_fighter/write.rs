//! Writing an [`AmlFighterFile`] as TOML in the layout of the bundled files (one table row per
//! line, each row labelled with its breakpoint), so an imported legacy deck reads like them.
//! Numbers use Rust's shortest round-trip form, so parsing the text gives the same file back.

use std::fmt::Write;

use super::file::{AmlFighterFile, BoundaryLine, RateFilter};

/// A number as TOML: shortest round-trip form, always with a decimal point or exponent.
fn num(v: f64) -> String {
    let s = format!("{v:?}");
    if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

fn list(values: &[f64]) -> String {
    let items: Vec<String> = values.iter().map(|v| num(*v)).collect();
    format!("[{}]", items.join(", "))
}

fn rows(out: &mut String, name: &str, rows: &[Vec<f64>], labels: &[f64], unit: &str) {
    let _ = writeln!(out, "{name} = [");
    for (i, row) in rows.iter().enumerate() {
        let label = labels.get(i).map(|l| num(*l)).unwrap_or_default();
        let _ = writeln!(out, "  {},  # {unit} {label}", list(row));
    }
    let _ = writeln!(out, "]");
}

fn line(l: &BoundaryLine) -> String {
    format!(
        "{{ m30 = {}, slope_hi_per_ft = {}, slope_lo_per_ft = {} }}",
        num(l.m30),
        num(l.slope_hi_per_ft),
        num(l.slope_lo_per_ft)
    )
}

fn quoted(s: &str) -> String {
    let mut q = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => q.push_str("\\\""),
            '\\' => q.push_str("\\\\"),
            '\n' => q.push_str("\\n"),
            c if c.is_control() => {
                let _ = write!(q, "\\u{:04X}", c as u32);
            }
            c => q.push(c),
        }
    }
    q.push('"');
    q
}

impl AmlFighterFile {
    /// The file as TOML text, preceded by `header` (each line written as a `#` comment).
    pub fn to_toml(&self, header: &str) -> String {
        let mut o = String::new();
        for l in header.lines() {
            let _ = writeln!(o, "# {l}");
        }
        let a = &self.aircraft;
        let _ = writeln!(o, "\n[aircraft]\nname = {}", quoted(&a.name));
        let _ = writeln!(o, "model = {}", quoted(&a.model));
        if let Some(d) = &a.description {
            let _ = writeln!(o, "description = {}", quoted(d));
        }
        let r = &self.reference;
        let _ = writeln!(
            o,
            "\n[reference]\nid = {}\nwing_area_ft2 = {}\nengine_count = {}\nweight_lb = {}",
            quoted(&r.id),
            num(r.wing_area_ft2),
            r.engine_count,
            num(r.weight_lb)
        );
        let g = &self.grids;
        let _ = writeln!(o, "\n[grids]");
        for (name, axis) in [
            ("lf_alt_ft", &g.lf_alt_ft),
            ("lf_mach", &g.lf_mach),
            ("thrust_alt_ft", &g.thrust_alt_ft),
            ("thrust_mach", &g.thrust_mach),
            ("aero_cl", &g.aero_cl),
            ("aero_mach", &g.aero_mach),
            ("limit_alt_ft", &g.limit_alt_ft),
            ("recovery_alt_ft", &g.recovery_alt_ft),
        ] {
            let _ = writeln!(o, "{name} = {}", list(axis));
        }
        let policy = match g.out_of_range {
            skyward_core::table::OutOfRange::Clamp => "clamp",
            skyward_core::table::OutOfRange::Error => "error",
        };
        let _ = writeln!(o, "out_of_range = \"{policy}\"");
        let _ = writeln!(
            o,
            "\n[load_factor]                    # rows: lf_alt_ft; columns: lf_mach"
        );
        rows(&mut o, "max_g", &self.load_factor.max_g, &g.lf_alt_ft, "ft");
        rows(
            &mut o,
            "sustained_g",
            &self.load_factor.sustained_g,
            &g.lf_alt_ft,
            "ft",
        );
        let _ = writeln!(
            o,
            "\n[thrust]                         # ONE engine, lbf; rows: thrust_alt_ft; columns: thrust_mach"
        );
        rows(
            &mut o,
            "idle_lbf",
            &self.thrust.idle_lbf,
            &g.thrust_alt_ft,
            "ft",
        );
        rows(
            &mut o,
            "mil_lbf",
            &self.thrust.mil_lbf,
            &g.thrust_alt_ft,
            "ft",
        );
        rows(
            &mut o,
            "ab_lbf",
            &self.thrust.ab_lbf,
            &g.thrust_alt_ft,
            "ft",
        );
        let _ = writeln!(
            o,
            "\n[aero]                           # rows: aero_cl; columns: aero_mach"
        );
        let ae = &self.aero;
        rows(
            &mut o,
            "alpha_retracted_deg",
            &ae.alpha_retracted_deg,
            &g.aero_cl,
            "C_L",
        );
        rows(
            &mut o,
            "alpha_extended_deg",
            &ae.alpha_extended_deg,
            &g.aero_cl,
            "C_L",
        );
        rows(&mut o, "cd_retracted", &ae.cd_retracted, &g.aero_cl, "C_L");
        rows(&mut o, "cd_extended", &ae.cd_extended, &g.aero_cl, "C_L");
        let l = &self.limits;
        let _ = writeln!(
            o,
            "\n[limits]\ncl_max = {}   # on thrust_mach",
            list(&l.cl_max)
        );
        let _ = writeln!(o, "mach_min = {}   # on limit_alt_ft", list(&l.mach_min));
        let _ = writeln!(o, "mach_max = {}   # on limit_alt_ft", list(&l.mach_max));
        rows(
            &mut o,
            "dive_recovery_deg",
            &l.dive_recovery_deg,
            &g.recovery_alt_ft,
            "ft",
        );
        let s = &self.speed_brake;
        let _ = writeln!(
            o,
            "\n[speed_brake]\ncd_increment = {}   # on thrust_mach\nm0 = {}\nmm = {}\nmc = {}\nfraction_at_mc = {}",
            list(&s.cd_increment),
            line(&s.m0),
            line(&s.mm),
            line(&s.mc),
            num(s.fraction_at_mc)
        );
        let pts = |p: &[[f64; 2]]| {
            let items: Vec<String> = p
                .iter()
                .map(|[h, m]| format!("[{}, {}]", num(*h), num(*m)))
                .collect();
            format!("[{}]", items.join(", "))
        };
        let _ = writeln!(
            o,
            "\n[slats]\nfull_boundary = {}\nzero_boundary = {}",
            pts(&self.slats.full_boundary),
            pts(&self.slats.zero_boundary)
        );
        let rt = &self.rates;
        let filter = match rt.rate_filter {
            RateFilter::Clamp => "clamp",
            RateFilter::Lag => "lag",
        };
        let _ = writeln!(
            o,
            "\n[rates]\np_max_deg_s = {}\nq_max_deg_s = {}\nr_max_deg_s = {}\nrate_filter = \"{filter}\"\ntau_s = {}",
            num(rt.p_max_deg_s),
            num(rt.q_max_deg_s),
            num(rt.r_max_deg_s),
            num(rt.tau_s)
        );
        for w in &self.weapon {
            let _ = writeln!(
                o,
                "\n[[weapon]]\nname = {}\nrange_min_ft = {}\nrange_max_ft = {}\ndev_max_deg = {}\nao_max_deg = {}",
                quoted(&w.name),
                num(w.range_min_ft),
                num(w.range_max_ft),
                num(w.dev_max_deg),
                num(w.ao_max_deg)
            );
        }
        o
    }
}
