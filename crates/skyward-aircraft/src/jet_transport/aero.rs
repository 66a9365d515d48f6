//! Aerodynamic model of the seed-000 jet transport: coefficients (seed eqs 2-15…2-22) and
//! loads with the seed's dynamic-pressure groups (spec nav4d-707 §4.2).
//!
//! Frames: forces in **wind axes** (lift ⟂ velocity, positive toward −z_wind, i.e. "up" in the
//! symmetry plane; drag positive along −x_wind; side force positive along +y_wind — the wind
//! vector of eq 2-14 is (−D, Y, −L)). Moments in **body axes** (roll about +x_body, pitch about
//! +y_body nose up, yaw about +z_body nose right). All angles rad, rates rad/s, SI.

use super::bands::LinearBands;
use super::controls::ControlDeflections;
use super::file::StallLaw;

/// The flow condition of one aerodynamic evaluation (everything but the controls), SI, rad.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AeroFlow {
    /// Mach number (TAS / speed of sound).
    pub mach: f64,
    /// Fuselage angle of attack α (body x / fuselage reference line), rad.
    pub alpha_rad: f64,
    /// Sideslip β, rad.
    pub beta_rad: f64,
    /// Body roll rate p, rad/s.
    pub p_rad_s: f64,
    /// Body pitch rate q, rad/s.
    pub q_rad_s: f64,
    /// Body yaw rate r, rad/s.
    pub r_rad_s: f64,
    /// True airspeed V, m/s.
    pub tas_m_s: f64,
    /// Air density ρ, kg/m³.
    pub density_kg_m3: f64,
}

/// Flight condition and controls for one aerodynamic evaluation (SI, rad).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AeroInput {
    /// The flow condition.
    pub flow: AeroFlow,
    /// Control-surface deflections (already limited; see [`super::ControlLimits::clamp`]).
    pub controls: ControlDeflections,
    /// Landing gear down (adds ΔC_D,gear).
    pub gear_down: bool,
}

/// The control-dependent parts of the coefficients (seed eqs 2-15…2-22), dimensionless: fixed
/// while the controls are, so a simulation forms them once per step (the controls are held
/// over the step) rather than at every Runge–Kutta stage. Each is the bracketed group the
/// coefficient functions add, so both routes give the same values.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AeroControlTerms {
    /// Lift-curve slope increment ΔC_Lα,F with flaps beyond the threshold (else 0), 1/rad.
    pub cl_alpha_increment_per_rad: f64,
    /// The control-dependent part of each coefficient: C_L `C_LδE·δE + C_LδF·(δF − δF,0)⁺`;
    /// C_D `ΔC_D,gear + C_DδF·(δF − δF,0)⁺ + C_DδB·δB`; C_y `C_yδR·δR`; C_l
    /// `C_lδA·δA + C_lδR·δR`; C_m `C_m0 + C_mδE·δE + C_mδF·(δF − δF,0)⁺` (with the constant);
    /// C_n `C_nδR·δR`.
    pub part: AeroCoefficients,
}

/// Dimensionless aerodynamic coefficients. Forces in wind axes, moments in body axes (module
/// doc). Moment coefficients include the damping terms with the non-dimensional rates
/// p̂ = p·b/(2V), q̂ = q·c̄/(2V), r̂ = r·b/(2V), which makes `q̄·S·b·cl_roll` equal to the seed's
/// `q̄Sb·[…] + ¼ρVSb²·C_lp·p` exactly (zero damping contribution when V = 0).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AeroCoefficients {
    /// Lift coefficient C_L (eq 2-15), wind axes.
    pub cl: f64,
    /// Drag coefficient C_D (eq 2-17), wind axes.
    pub cd: f64,
    /// Side-force coefficient C_y (eq 2-19), wind axes.
    pub cy: f64,
    /// Rolling-moment coefficient C_l (eq 2-20), body axes, reference q̄Sb.
    pub cl_roll: f64,
    /// Pitching-moment coefficient C_m (eq 2-21), body axes, reference q̄Sc̄.
    pub cm_pitch: f64,
    /// Yawing-moment coefficient C_n (eq 2-22), body axes, reference q̄Sb.
    pub cn_yaw: f64,
}

/// Aerodynamic forces (wind axes) and moments (body axes), SI.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AeroLoads {
    /// Lift L, N (wind axes, toward −z_wind).
    pub lift_n: f64,
    /// Drag D, N (wind axes, toward −x_wind).
    pub drag_n: f64,
    /// Side force Y, N (wind axes, toward +y_wind).
    pub side_n: f64,
    /// Rolling moment L, N·m (body x, right wing down positive).
    pub roll_moment_n_m: f64,
    /// Pitching moment M, N·m (body y, nose up positive).
    pub pitch_moment_n_m: f64,
    /// Yawing moment N, N·m (body z, nose right positive).
    pub yaw_moment_n_m: f64,
}

/// Lift coefficients, SI (per rad). Seed eqs 2-15, 2-16; spec §4.3.
#[derive(Debug, Clone, PartialEq)]
pub struct LiftModel {
    /// C_Lα(M) = `c[0] + c[1]·M + c[2]·M²`, per rad.
    pub cl_alpha_poly_per_rad: [f64; 3],
    /// Wing incidence: α0 = α + incidence, rad (1.9°).
    pub incidence_rad: f64,
    /// Flap angle above which the flap lift/drag increments act, rad (6°).
    pub flap_threshold_rad: f64,
    /// ΔC_Lα,F with flaps above the threshold, per rad (1.081).
    pub cl_alpha_flap_increment_per_rad: f64,
    /// C_LδF per rad of flap above the threshold (0.0143/deg).
    pub cl_flap_per_rad: f64,
    /// C_LδE per rad of elevator (0.0055/deg).
    pub cl_elevator_per_rad: f64,
    /// Critical wing angle α0,s, rad (17.9°).
    pub stall_alpha0_rad: f64,
    /// Law above α0,s (spec §11 item 9).
    pub stall_law: StallLaw,
}

/// Drag coefficients, SI. Seed eq 2-17; spec §4.4.
#[derive(Debug, Clone, PartialEq)]
pub struct DragModel {
    /// C_Dmin(M) bands (Mach → dimensionless).
    pub cd_min: LinearBands,
    /// k(M) bands (Mach → dimensionless), drag term k·C_L².
    pub k: LinearBands,
    /// ΔC_D,gear with the gear down.
    pub cd_gear: f64,
    /// C_DδF per rad of flap above the lift flap threshold (spec §11 item 8).
    pub cd_flap_per_rad: f64,
    /// C_DδB per rad of spoiler.
    pub cd_spoiler_per_rad: f64,
}

/// Side-force, rolling, pitching and yawing derivatives, SI (per rad). Eqs 2-19…2-22.
#[derive(Debug, Clone, PartialEq)]
pub struct MomentModel {
    /// C_yβ, per rad.
    pub cy_beta_per_rad: f64,
    /// C_yδR, per rad.
    pub cy_rudder_per_rad: f64,
    /// C_lβ, per rad.
    pub cl_beta_per_rad: f64,
    /// C_lδA, per rad.
    pub cl_aileron_per_rad: f64,
    /// C_lδR, per rad.
    pub cl_rudder_per_rad: f64,
    /// C_lp, per rad (with ¼ρVSb²·p).
    pub cl_p_per_rad: f64,
    /// C_m0.
    pub cm_0: f64,
    /// C_mα, per rad of fuselage α.
    pub cm_alpha_per_rad: f64,
    /// C_mδE, per rad (spec §11 item 8).
    pub cm_elevator_per_rad: f64,
    /// Flap angle above which C_mδF acts, rad (14°).
    pub cm_flap_threshold_rad: f64,
    /// C_mδF, per rad above the threshold (spec §11 item 8).
    pub cm_flap_per_rad: f64,
    /// C_mq + C_mα̇, per rad (with ¼ρVSc̄²·q).
    pub cm_q_plus_alpha_dot_per_rad: f64,
    /// C_nβ, per rad.
    pub cn_beta_per_rad: f64,
    /// C_nδR, per rad.
    pub cn_rudder_per_rad: f64,
    /// C_nr, per rad (with ¼ρVSb²·r).
    pub cn_r_per_rad: f64,
}

/// The complete aerodynamic model with its reference geometry (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct AeroModel {
    /// Wing reference area S, m².
    pub wing_area_m2: f64,
    /// Span b, m.
    pub span_m: f64,
    /// Mean chord c̄, m.
    pub mean_chord_m: f64,
    /// Lift law.
    pub lift: LiftModel,
    /// Drag law.
    pub drag: DragModel,
    /// Side force and moments.
    pub moments: MomentModel,
}

/// Static (non-damping) moment coefficients: the bracketed terms of eqs 2-20…2-22.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StaticMomentCoefficients {
    /// C_lβ·β + C_lδA·δA + C_lδR·δR.
    pub cl_roll: f64,
    /// C_m0 + C_mα·α + C_mδE·δE + C_mδF·(δF − 14°)⁺.
    pub cm_pitch: f64,
    /// C_nβ·β + C_nδR·δR.
    pub cn_yaw: f64,
}

impl AeroModel {
    /// Lift-curve slope C_Lα(M), per rad (seed eq 2-16): 4.584 − 2.220·M + 5.387·M².
    #[inline(always)]
    pub fn cl_alpha_per_rad(&self, mach: f64) -> f64 {
        let [c0, c1, c2] = self.lift.cl_alpha_poly_per_rad;
        c0 + c1 * mach + c2 * mach * mach
    }

    /// Wing zero-lift angle α0 = α + incidence, rad (spec §2.4; listing 1.9°).
    #[inline(always)]
    pub fn wing_alpha0_rad(&self, alpha_rad: f64) -> f64 {
        alpha_rad + self.lift.incidence_rad
    }

    /// Effective wing angle after the stall law (spec §4.3, §11 item 9), rad: unchanged up to
    /// α0,s; above, `2·α0,s − α0` (mirror) or `α0,s` (clamp). Negative stall is not modelled.
    #[inline(always)]
    pub fn effective_alpha0_rad(&self, alpha0_rad: f64) -> f64 {
        let stall = self.lift.stall_alpha0_rad;
        if alpha0_rad <= stall {
            return alpha0_rad;
        }
        match self.lift.stall_law {
            StallLaw::Mirror => 2.0 * stall - alpha0_rad,
            StallLaw::Clamp => stall,
        }
    }

    /// The control parts of C_L (seed eq 2-15): the slope increment ΔC_Lα,F and
    /// `C_LδE·δE + C_LδF·(δF − 6°)`, both only for δF > 6° (the flap terms). Angles rad.
    #[inline(always)]
    fn lift_control_terms(&self, elevator_rad: f64, flap_rad: f64) -> (f64, f64) {
        let l = &self.lift;
        let flaps_active = flap_rad > l.flap_threshold_rad;
        let (increment, flap_term) = if flaps_active {
            (
                l.cl_alpha_flap_increment_per_rad,
                l.cl_flap_per_rad * (flap_rad - l.flap_threshold_rad),
            )
        } else {
            (0.0, 0.0)
        };
        (increment, l.cl_elevator_per_rad * elevator_rad + flap_term)
    }

    /// The control part of C_D (seed eq 2-17): `ΔC_D,gear + C_DδF·(δF − 6°)⁺ + C_DδB·δB`.
    #[inline(always)]
    fn drag_control_term(&self, gear_down: bool, flap_rad: f64, spoiler_rad: f64) -> f64 {
        let d = &self.drag;
        let flap_excess = flap_rad - self.lift.flap_threshold_rad;
        let flap_term = if flap_excess > 0.0 {
            d.cd_flap_per_rad * flap_excess
        } else {
            0.0
        };
        (if gear_down { d.cd_gear } else { 0.0 }) + flap_term + d.cd_spoiler_per_rad * spoiler_rad
    }

    /// The control (and constant) parts of the static moment coefficients (seed eqs
    /// 2-20…2-22): roll `C_lδA·δA + C_lδR·δR`, pitch `C_m0 + C_mδE·δE + C_mδF·(δF − δF,0)⁺`,
    /// yaw `C_nδR·δR`.
    #[inline(always)]
    fn moment_control_terms(&self, c: &ControlDeflections) -> StaticMomentCoefficients {
        let m = &self.moments;
        let flap_excess = c.flap_rad - m.cm_flap_threshold_rad;
        let flap_term = if flap_excess > 0.0 {
            m.cm_flap_per_rad * flap_excess
        } else {
            0.0
        };
        StaticMomentCoefficients {
            cl_roll: m.cl_aileron_per_rad * c.aileron_rad + m.cl_rudder_per_rad * c.rudder_rad,
            cm_pitch: m.cm_0 + m.cm_elevator_per_rad * c.elevator_rad + flap_term,
            cn_yaw: m.cn_rudder_per_rad * c.rudder_rad,
        }
    }

    /// Every control-dependent term of the coefficients ([`AeroControlTerms`]) for the
    /// deflections `c` and the gear.
    #[inline(always)]
    pub fn control_terms(&self, c: &ControlDeflections, gear_down: bool) -> AeroControlTerms {
        let (cl_alpha_increment_per_rad, cl) = self.lift_control_terms(c.elevator_rad, c.flap_rad);
        let moments = self.moment_control_terms(c);
        AeroControlTerms {
            cl_alpha_increment_per_rad,
            part: AeroCoefficients {
                cl,
                cd: self.drag_control_term(gear_down, c.flap_rad, c.spoiler_rad),
                cy: self.moments.cy_rudder_per_rad * c.rudder_rad,
                cl_roll: moments.cl_roll,
                cm_pitch: moments.cm_pitch,
                cn_yaw: moments.cn_yaw,
            },
        }
    }

    /// C_L from the Mach number, the fuselage α and the control terms:
    /// `(C_Lα(M) + ΔC_Lα,F)·α0,eff + terms.part.cl` (seed eq 2-15).
    #[inline(always)]
    fn lift_coefficient_with(&self, mach: f64, alpha_rad: f64, t: &AeroControlTerms) -> f64 {
        let slope = self.cl_alpha_per_rad(mach) + t.cl_alpha_increment_per_rad;
        // The α term (the last to be known in a simulation step) is added last.
        slope * self.effective_alpha0_rad(self.wing_alpha0_rad(alpha_rad)) + t.part.cl
    }

    /// C_D from the Mach number, C_L and the control term: `C_Dmin(M) + terms.part.cd + k(M)·C_L²`
    /// (seed eq 2-17).
    #[inline(always)]
    fn drag_coefficient_with(&self, mach: f64, cl: f64, control_cd: f64) -> f64 {
        // The C_L term (the last to be known in a simulation step) is added last.
        self.cd_min(mach) + control_cd + self.induced_drag_factor(mach) * cl * cl
    }

    /// The force coefficients and the static moment brackets (no damping terms) from the
    /// flow and the control terms (seed eqs 2-15…2-22): what [`AeroModel::coefficients`] and
    /// [`AeroModel::loads_with`] share.
    #[inline(always)]
    fn static_coefficients_with(&self, f: &AeroFlow, t: &AeroControlTerms) -> AeroCoefficients {
        let m = &self.moments;
        let cl = self.lift_coefficient_with(f.mach, f.alpha_rad, t);
        AeroCoefficients {
            cl,
            cd: self.drag_coefficient_with(f.mach, cl, t.part.cd),
            cy: m.cy_beta_per_rad * f.beta_rad + t.part.cy,
            cl_roll: m.cl_beta_per_rad * f.beta_rad + t.part.cl_roll,
            // The α term (the last to be known in a simulation step) is added last.
            cm_pitch: t.part.cm_pitch + m.cm_alpha_per_rad * f.alpha_rad,
            cn_yaw: m.cn_beta_per_rad * f.beta_rad + t.part.cn_yaw,
        }
    }

    /// Lift coefficient C_L (seed eq 2-15), dimensionless, wind axes:
    /// `(C_Lα(M) + ΔC_Lα,F)·α0,eff + C_LδE·δE + C_LδF·(δF − 6°)`, flap terms only for δF > 6°.
    /// `alpha_rad` is the fuselage α; `elevator_rad`, `flap_rad` in rad.
    #[inline(always)]
    pub fn lift_coefficient(
        &self,
        mach: f64,
        alpha_rad: f64,
        elevator_rad: f64,
        flap_rad: f64,
    ) -> f64 {
        let (cl_alpha_increment_per_rad, cl) = self.lift_control_terms(elevator_rad, flap_rad);
        let t = AeroControlTerms {
            cl_alpha_increment_per_rad,
            part: AeroCoefficients {
                cl,
                ..AeroCoefficients::default()
            },
        };
        self.lift_coefficient_with(mach, alpha_rad, &t)
    }

    /// Minimum drag coefficient C_Dmin(M) (seed eq 2-17, Mach bands), dimensionless.
    #[inline(always)]
    pub fn cd_min(&self, mach: f64) -> f64 {
        self.drag.cd_min.eval(mach)
    }

    /// Induced-drag factor k(M) (seed eq 2-17, Mach bands), dimensionless.
    #[inline(always)]
    pub fn induced_drag_factor(&self, mach: f64) -> f64 {
        self.drag.k.eval(mach)
    }

    /// Drag coefficient C_D (seed eq 2-17), dimensionless, wind axes:
    /// `C_Dmin(M) + ΔC_D,gear + C_DδF·(δF − 6°)⁺ + C_DδB·δB + k(M)·C_L²`, with `cl` the total
    /// lift coefficient. Angles rad.
    #[inline(always)]
    pub fn drag_coefficient(
        &self,
        mach: f64,
        cl: f64,
        gear_down: bool,
        flap_rad: f64,
        spoiler_rad: f64,
    ) -> f64 {
        self.drag_coefficient_with(
            mach,
            cl,
            self.drag_control_term(gear_down, flap_rad, spoiler_rad),
        )
    }

    /// Side-force coefficient C_y = C_yβ·β + C_yδR·δR (seed eq 2-19), wind axes. Angles rad.
    #[inline(always)]
    pub fn side_force_coefficient(&self, beta_rad: f64, rudder_rad: f64) -> f64 {
        self.moments.cy_beta_per_rad * beta_rad + self.moments.cy_rudder_per_rad * rudder_rad
    }

    /// The static bracketed terms of the moment equations (seed eqs 2-20…2-22), body axes:
    /// `C_lβ·β + (C_lδA·δA + C_lδR·δR)`, `(C_m0 + C_mδE·δE + C_mδF·(δF − δF,0)⁺) + C_mα·α`,
    /// `C_nβ·β + C_nδR·δR`. Pitch uses the **fuselage** α (spec §4.6). Angles rad.
    #[inline(always)]
    pub fn static_moment_coefficients(&self, input: &AeroInput) -> StaticMomentCoefficients {
        let s = self.static_coefficients_with(
            &input.flow,
            &self.control_terms(&input.controls, input.gear_down),
        );
        StaticMomentCoefficients {
            cl_roll: s.cl_roll,
            cm_pitch: s.cm_pitch,
            cn_yaw: s.cn_yaw,
        }
    }

    /// All six coefficients (forces wind axes, moments body axes; see [`AeroCoefficients`]).
    /// Seed eqs 2-15…2-22. Damping uses p̂ = pb/2V, q̂ = qc̄/2V, r̂ = rb/2V (0 when V ≤ 0).
    #[inline]
    pub fn coefficients(&self, input: &AeroInput) -> AeroCoefficients {
        let f = &input.flow;
        let s =
            self.static_coefficients_with(f, &self.control_terms(&input.controls, input.gear_down));
        let half_over_v = if f.tas_m_s > 0.0 {
            0.5 / f.tas_m_s
        } else {
            0.0
        };
        let m = &self.moments;
        AeroCoefficients {
            cl_roll: s.cl_roll + m.cl_p_per_rad * f.p_rad_s * self.span_m * half_over_v,
            cm_pitch: s.cm_pitch
                + m.cm_q_plus_alpha_dot_per_rad * f.q_rad_s * self.mean_chord_m * half_over_v,
            cn_yaw: s.cn_yaw + m.cn_r_per_rad * f.r_rad_s * self.span_m * half_over_v,
            ..s
        }
    }

    /// Forces (wind axes) and moments (body axes), SI, exactly as the seed forms them
    /// (spec §4.2, eqs 2-15…2-22): forces q̄S·C; roll and yaw `q̄Sb·[static] + ¼ρVSb²·C·(p or r)`;
    /// pitch `q̄Sc̄·[static] + ¼ρVSc̄²·(C_mq + C_mα̇)·q`, q̄ = ½ρV². The damping groups are
    /// applied directly (no division by V), so the loads are finite at V = 0.
    #[inline(always)]
    pub fn loads(&self, input: &AeroInput) -> AeroLoads {
        self.loads_with(
            &input.flow,
            &self.control_terms(&input.controls, input.gear_down),
        )
    }

    /// [`AeroModel::loads`] from the flow and the control terms formed beforehand
    /// ([`AeroModel::control_terms`]; a simulation forms them once per step).
    #[inline(always)]
    pub fn loads_with(&self, f: &AeroFlow, t: &AeroControlTerms) -> AeroLoads {
        let rho = f.density_kg_m3;
        let v = f.tas_m_s;
        let (s, b, cbar) = (self.wing_area_m2, self.span_m, self.mean_chord_m);
        let qbar_pa = 0.5 * rho * v * v;
        let qs = qbar_pa * s;
        let st = self.static_coefficients_with(f, t);
        let m = &self.moments;
        let damping_lateral = 0.25 * rho * v * s * b * b; // ¼ρVSb², N·m·s
        let damping_pitch = 0.25 * rho * v * s * cbar * cbar; // ¼ρVSc̄², N·m·s
        AeroLoads {
            lift_n: qs * st.cl,
            drag_n: qs * st.cd,
            side_n: qs * st.cy,
            roll_moment_n_m: qs * b * st.cl_roll + damping_lateral * m.cl_p_per_rad * f.p_rad_s,
            pitch_moment_n_m: qs * cbar * st.cm_pitch
                + damping_pitch * m.cm_q_plus_alpha_dot_per_rad * f.q_rad_s,
            yaw_moment_n_m: qs * b * st.cn_yaw + damping_lateral * m.cn_r_per_rad * f.r_rad_s,
        }
    }
}
