use isect::cylinder::Cylinder;
use isect::reference::{Query, ray_cylinder};
use isect::{Axis, Interval, Ray, Shape, Vec3};
#[test]
fn scratch() {
    let q = Query {
        origin: [
            7.569140936495244e-173,
            4.7635076095283985e-173,
            3.341845099742357e-173,
        ],
        direction: [
            -4.6207401505956924e-116,
            -4.067949654611886e-116,
            -1.785851252354081e-116,
        ],
        t_min: 1.290459607154585e-57,
        t_max: 1.9884617311614106e-57,
    };
    let c = Cylinder::new(
        Vec3::new(
            1.3320546120516484e-173,
            -3.6232806478730825e-174,
            1.0483669036192843e-174,
        ),
        Axis::Z,
        1.3551131100063183e-173,
        6.775565550031591e-174,
    );
    let ray = Ray::new(Vec3::from(q.origin), Vec3::from(q.direction));
    let h = c.closest_hit(&ray, Interval::new(q.t_min, q.t_max));
    println!("{h:?}");
    let o = ray_cylinder(
        &q,
        [c.center.x, c.center.y, c.center.z],
        2,
        c.half_height,
        c.radius,
    );
    println!("{o:?}");
}
