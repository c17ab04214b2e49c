//! OpenSim contact and ligament forces -> our `contact` and `ligaments` blocks.
//!
//! HuntCrossleyForce follows Simbody's law: the sphere and the half-space listed in one
//! ContactParameters share its stiffness k, which Simbody combines as
//! k_eff = (k^(-2/3) + k^(-2/3))^(-3/2) before F = 4/3 k_eff sqrt(R) d^1.5 (1 + 1.5 c d_dot);
//! we write k_eff as the material `modulus`. CoordinateLimitForce keeps OpenSim's form, with
//! its per-degree stiffness and damping and its degree limits turned into radians.

use super::osim::Version;
use super::xml::{path_leaf, Xml, R};
use super::yaml_out::{num, nums, quoted, Yaml};
use roxmltree::Node;

/// Whether a force acts (OpenSim 3 `isDisabled`, OpenSim 4 `appliesForce`).
pub(super) fn enabled(x: &Xml, f: Node) -> R<bool> {
    Ok(x.bool(f, "isDisabled")? != Some(true) && x.bool(f, "appliesForce")? != Some(false))
}

fn forces<'a>(x: &Xml, model: Node<'a, 'a>, tag: &str) -> R<Vec<Node<'a, 'a>>> {
    let Some(fs) = x.child(model, "ForceSet") else { return Ok(vec![]) };
    let mut out = Vec::new();
    for f in x.objects(fs) {
        if f.tag_name().name() == tag && enabled(x, f)? {
            out.push(f);
        }
    }
    Ok(out)
}

struct Material {
    stiffness: f64,
    dissipation: f64,
    friction: [f64; 3],
    transition: f64,
    line: u64,
}

/// The contact parameters of one HuntCrossleyForce and the geometry names they list.
fn read_hunt_crossley(x: &Xml, f: Node) -> R<(Material, Vec<String>)> {
    x.only(f, &["isDisabled", "appliesForce", "HuntCrossleyForce__ContactParametersSet", "contact_parameters", "transition_velocity"])?;
    let set = x.elements(f).find(|c| c.tag_name().name().ends_with("ContactParametersSet") || c.tag_name().name() == "contact_parameters")
        .ok_or_else(|| x.err(f, "contact_parameters", "HuntCrossleyForce without contact parameters"))?;
    let params = x.objects(set);
    let [p] = params.as_slice() else {
        return Err(x.err(set, "contact_parameters", "exactly one ContactParameters per HuntCrossleyForce is supported"));
    };
    x.only(*p, &["geometry", "stiffness", "dissipation", "static_friction", "dynamic_friction", "viscous_friction"])?;
    let geometry = x.text(*p, "geometry").unwrap_or("").split_whitespace().map(str::to_string).collect();
    let m = Material {
        stiffness: x.num_req(*p, "stiffness")?,
        dissipation: x.num_req(*p, "dissipation")?,
        friction: [x.num(*p, "static_friction")?.unwrap_or(0.0), x.num(*p, "dynamic_friction")?.unwrap_or(0.0),
            x.num(*p, "viscous_friction")?.unwrap_or(0.0)],
        transition: x.num(f, "transition_velocity")?.unwrap_or(0.01),
        line: x.line(*p),
    };
    if !(m.stiffness > 0.0) || m.dissipation < 0.0 || m.friction.iter().any(|v| *v < 0.0) || !(m.transition > 0.0) {
        return Err(x.err(*p, "stiffness", "stiffness and transition velocity must be positive, dissipation and friction non-negative"));
    }
    Ok((m, geometry))
}

struct Geometry {
    name: String,
    body: String,
    loc: Vec<f64>,
    radius: Option<f64>,
    line: u64,
}

fn read_geometry(x: &Xml, model: Node, version: Version) -> R<Vec<Geometry>> {
    let Some(set) = x.child(model, "ContactGeometrySet") else { return Ok(vec![]) };
    let mut out = Vec::new();
    for g in x.objects(set) {
        let t = g.tag_name().name();
        if t != "ContactSphere" && t != "ContactHalfSpace" {
            return Err(x.err(g, t, format!("contact geometry <{t}> is not supported (ContactSphere, ContactHalfSpace)")));
        }
        x.only(g, &["body_name", "socket_frame", "location", "orientation", "radius"])?;
        let body = match version {
            Version::V3 => x.text(g, "body_name"),
            Version::V4 => x.text(g, "socket_frame"),
        }.map(|b| path_leaf(b).to_string()).ok_or_else(|| x.err(g, "body_name", "contact geometry without a body"))?;
        let orient = x.vec_n(g, "orientation", 3)?.unwrap_or(vec![0.0; 3]);
        if t == "ContactHalfSpace" && (body != "ground" || orient[0] != 0.0 || orient[1] != 0.0
            || (orient[2] + std::f64::consts::FRAC_PI_2).abs() > 1e-9) {
            return Err(x.err(g, "orientation", "only a ground half-space with orientation 0 0 -pi/2 (normal +y) is supported"));
        }
        let radius = if t == "ContactSphere" { Some(x.num_req(g, "radius")?) } else { None };
        out.push(Geometry { name: x.name_attr(g), body, loc: x.vec_n(g, "location", 3)?.unwrap_or(vec![0.0; 3]), radius, line: x.line(g) });
    }
    Ok(out)
}

pub(super) fn write_contact(x: &Xml, model: Node, version: Version, y: &mut Yaml) -> R<()> {
    let hc = forces(x, model, "HuntCrossleyForce")?;
    if hc.is_empty() {
        return Ok(());
    }
    let geometry = read_geometry(x, model, version)?;
    let mut spheres: Vec<&Geometry> = Vec::new();
    let mut material: Option<Material> = None;
    let mut ground: Option<&Geometry> = None;
    for f in &hc {
        let (m, names) = read_hunt_crossley(x, *f)?;
        if let Some(prev) = &material
            && (prev.stiffness, prev.dissipation, prev.friction, prev.transition) != (m.stiffness, m.dissipation, m.friction, m.transition) {
                return Err(x.err(*f, "contact_parameters", "all HuntCrossleyForces must share one set of contact parameters"));
            }
        for n in names {
            let g = geometry.iter().find(|g| g.name == n).ok_or_else(|| x.err(*f, "geometry", format!("unknown contact geometry `{n}`")))?;
            if g.radius.is_some() { spheres.push(g) } else { ground = Some(g) }
        }
        material = Some(m);
    }
    let (Some(m), Some(g)) = (material, ground) else {
        return Err(x.err(hc[0], "geometry", "a HuntCrossleyForce must list the ground half-space and its spheres"));
    };
    let k_eff = (2.0 * m.stiffness.powf(-2.0 / 3.0)).powf(-1.5);
    y.line(Some(g.line), format!("contact:  # <ContactGeometrySet>, <HuntCrossleyForce> line {} (Simbody's law)", m.line));
    y.line(Some(g.line), format!("  ground_height: {}  # <ContactHalfSpace {}> location y", num(g.loc[1]), g.name));
    y.line(Some(m.line), format!("  material: {{modulus: {}, dissipation: {}, static_friction: {}, dynamic_friction: {}, \
        viscous_friction: {}, transition_velocity: {}}}  # modulus = (2 k^(-2/3))^(-3/2), k = {}",
        num(k_eff), num(m.dissipation), num(m.friction[0]), num(m.friction[1]), num(m.friction[2]), num(m.transition), num(m.stiffness)));
    y.line(None, "  spheres:");
    for s in spheres {
        y.line(Some(s.line), format!("    - {{name: {}, body: {}, pos: {}, radius: {}}}  # <ContactSphere> line {}",
            quoted(&s.name), quoted(&s.body), nums(&s.loc[..2]), num(s.radius.unwrap_or(0.0)), s.line));
    }
    Ok(())
}

pub(super) fn write_ligaments(x: &Xml, model: Node, y: &mut Yaml) -> R<()> {
    let limits = forces(x, model, "CoordinateLimitForce")?;
    if limits.is_empty() {
        return Ok(());
    }
    y.line(None, "ligaments:  # <CoordinateLimitForce>: per-degree stiffness and damping and degree limits, in radians here");
    let deg = std::f64::consts::PI / 180.0;
    for f in limits {
        x.only(f, &["isDisabled", "appliesForce", "coordinate", "upper_stiffness", "upper_limit", "lower_stiffness",
            "lower_limit", "damping", "transition", "compute_dissipation_energy"])?;
        let c = x.text(f, "coordinate").ok_or_else(|| x.err(f, "coordinate", "CoordinateLimitForce needs <coordinate>"))?;
        let v = |k: &str| x.num_req(f, k);
        // Rotational coordinates are in degrees in the file (OpenSim converts them); our
        // ligaments all act on angles, so the conversion is unconditional here and the
        // compiler rejects a ligament on a translational coordinate.
        y.line(Some(x.line(f)), format!("  - {{coordinate: {}, range: {}, stiffness: {}, lower_stiffness: {}, damping: {}, \
            transition: {}, damping_model: coordinate_limit_force}}  # <CoordinateLimitForce {}> line {}",
            quoted(path_leaf(c)), nums(&[v("lower_limit")? * deg, v("upper_limit")? * deg]), num(v("upper_stiffness")? / deg),
            num(v("lower_stiffness")? / deg), num(v("damping")? / deg), num(v("transition")? * deg), x.name_attr(f), x.line(f)));
    }
    Ok(())
}
