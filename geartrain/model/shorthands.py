"""The per-kind shorthands of a train: ``add_gear``, ``add_mesh`` ... and the queries by
kind (``gears``, ``meshes`` ...), as a table over the registry's kinds.

Each shorthand is the generic :meth:`~geartrain.model.train.GearTrain.add_body` or
:meth:`~geartrain.model.train.GearTrain.add_element` of one kind with that kind's
fields spelled out as keywords (for a reader, an editor's completion and the
docstrings); :data:`SHORTHANDS` tables which kind each one writes, and a test checks
that every built-in kind has one and that each writes exactly its kind. A kind from
outside needs none: ``add_body(kind, ...)`` and ``add_element(kind, ...)`` take any
registered kind.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from geartrain.components import GROUND, inline_kind
from geartrain.model import beam_shafts as _beams
from geartrain.model.planetary import add_planetary

#: The shorthand of each built-in kind: ``{method: kind name}``.
SHORTHANDS = {
    "add_gear": "gear",
    "add_ring": "ring",
    "add_carrier": "carrier",
    "add_inertia": "inertia",
    "add_mesh": "mesh",
    "add_internal_mesh": "internal_mesh",
    "add_shaft": "shaft",
    "add_bearing": "bearing",
    "add_pin": "pin",
    "add_torsion": "torsion",
    "add_joint": "joint",
}
#: Builders that write several kinds at once (beam shafts in 3-D trains,
#: :mod:`geartrain.model.beam_shafts`): ``{method: kinds written}``.
BUILDERS = {
    "add_beam": ("beam_node", "beam"),
    "add_disk": ("disk", "joint"),
}


#: The fields :meth:`Shorthands.support` always reports (those of a planar bearing).
PLANAR_SUPPORT = ("kx", "ky", "cx", "cy")


class Shorthands:
    """The per-kind shorthands (mixed into :class:`~geartrain.model.train.GearTrain`,
    whose ``add_body``, ``add_element`` and queries they call)."""

    def add_gear(
        self,
        name: str,
        *,
        mass: float | None = None,
        inertia: float | None = None,
        base_radius: float | None = None,
        bearing: Any = None,
        torsion: Any = None,
        teeth: int = 0,
        **design: Any,
    ) -> None:
        """Add a gear (a rigid disk), optionally on its own bearing to ground.

        Parameters
        ----------
        name : str
            Unique node name; DOFs are ``name.x``, ``name.y``, ``name.theta``.
        mass, inertia, base_radius : float
            Positive and finite. ``inertia`` is the polar mass moment of inertia.
        bearing : dict, (kx, ky), "rigid" or None
            Support stiffness in x and y (``{"kx", "ky"}``, optional damping
            ``{"cx", "cy"}``): a bearing element named ``name`` to ground. ``"rigid"``
            fixes ``x`` and ``y`` (not DOFs); ``None`` leaves the centre free (or for
            :meth:`add_bearing` to support).
        torsion : float, dict, "rigid" or None
            A torsional support to ground (its stiffness, or ``{"stiffness",
            "damping"}``), named ``name.torsion``; ``"rigid"`` holds ``theta``; ``None``
            or 0: free.
        teeth : int
            Number of teeth, a whole number >= 5 (0: not given). Kinematics
            (:meth:`speeds`) takes a mesh's speed ratio from the teeth of its gears when
            both have them, and gives its mesh frequency.
        **design
            Design data (``docs/design_data.md``): ``module`` (normal module, m),
            ``face_width`` (m), ``pressure_angle`` (degrees, default 20),
            ``helix_angle`` (degrees, default 0), ``shift`` (profile shift coefficient,
            default 0), ``bore`` (m, default 0), ``material`` (a name of
            :data:`geartrain.geometry.MATERIALS` or ``{"E", "nu", "density"}``,
            default ``"steel"``), ``addendum``, ``dedendum`` (the basic rack's
            h_aP/m_n and h_fP/m_n, default 1 and 1.25), ``web``, ``rim`` (a
            web-and-rim blank: b_s/b and s_R in m) and ``hub`` (its hub diameter, m).
            With them (and ``teeth``) ``base_radius`` is ``d_b / 2`` and ``mass``,
            ``inertia`` those of a disk of the mean diameter ``(d_a + d_f) / 2`` with
            the bore (or of the web-and-rim wheel); an explicit value overrides.
            ``position=(x, y)``: the gear's centre (m, global frame); a mesh between
            two positioned gears derives its LOA ``angle`` from the centres
            (:meth:`add_mesh`).
        """
        self._supported(
            "gear", name, bearing, torsion, mass=mass, inertia=inertia,
            base_radius=base_radius, teeth=teeth, **design,
        )  # fmt: skip

    def add_ring(
        self,
        name: str,
        *,
        mass: float | None = None,
        inertia: float | None = None,
        base_radius: float | None = None,
        bearing: Any = None,
        torsion: Any = None,
        teeth: int = 0,
        **design: Any,
    ) -> None:
        """Add a ring gear (internal teeth). Only internal meshes
        (:meth:`add_internal_mesh`) join it.

        Parameters
        ----------
        name : str
            Unique node name; DOFs are ``name.x``, ``name.y``, ``name.theta``.
        mass, inertia, base_radius : float, optional
            Positive and finite, in the train's units; ``inertia`` is the polar mass
            moment of inertia, ``base_radius`` the base radius the internal meshes
            read. Required unless derived from the design data.
        bearing : dict, (kx, ky), "rigid" or None, optional
            Its support in x and y, as for :meth:`add_gear`.
        torsion : float, dict, "rigid" or None, optional
            Its torsional support to ground, as for :meth:`add_gear` (a ring held in
            its housing: ``"rigid"`` or a stiffness).
        teeth : int, optional
            Number of (internal) teeth, a whole number >= 5; default 0: not given.
        **design
            The design data of :meth:`add_gear` (no ``bore``), plus
            ``outer_diameter`` (m), the rim's: it makes the blank an annulus from the
            teeth's mean diameter out to it, so that mass and inertia are derived
            too; ``internal`` may be given, true.
        """
        self._supported(
            "ring", name, bearing, torsion, mass=mass, inertia=inertia,
            base_radius=base_radius, teeth=teeth, **design,
        )  # fmt: skip

    def add_carrier(
        self,
        name: str,
        *,
        mass: float,
        inertia: float,
        radius: float,
        bearing: Any = None,
        torsion: Any = None,
        diametral_inertia: float = 0.0,
    ) -> None:
        """Add a planet carrier whose pins (:meth:`add_pin`) lie on the circle of
        ``radius``.

        Parameters
        ----------
        name : str
            Unique node name; DOFs are ``name.x``, ``name.y``, ``name.theta``.
        mass, inertia : float
            Its mass and polar mass moment of inertia, positive, in the train's units.
        radius : float
            The radius of the circle the planet centres (the pins) lie on, > 0.
        bearing : dict, (kx, ky), "rigid" or None, optional
            Its support in x and y, as for :meth:`add_gear`; default None: free.
        torsion : float, dict, "rigid" or None, optional
            Its torsional support to ground, as for :meth:`add_gear`; default None.
        diametral_inertia : float, optional
            3-D trains: its mass moment of inertia about a diameter (tilting); 0:
            massless tilting.
        """
        self._supported(
            "carrier", name, bearing, torsion, mass=mass, inertia=inertia, radius=radius,
            diametral_inertia=diametral_inertia,
        )  # fmt: skip

    def add_internal_mesh(self, ring: str, planet: str, *, name: str | None = None, **fields):
        """Add an internal mesh from ``ring`` to the gear ``planet`` inside it: the fields
        of :meth:`add_mesh`, with ``angle`` the LOA angle from the ring to the planet
        (derived from the centres of a positioned ring and planet, with
        ``driver_sense`` the ring's sense as the driving end).

        Parameters
        ----------
        ring : str
            The ring (a ``ring`` body), the mesh's first end.
        planet : str
            The gear inside it, the second end.
        name : str, optional
            Unique element name; default ``"ring-planet"``.
        **fields
            The internal mesh's fields, as the keywords of :meth:`add_mesh`
            (``stiffness`` required; ``ste``, ``friction``, ``angle``, ``damping``,
            ``phase`` ...).

        Returns
        -------
        str
            The element's name (default ``"ring-planet"``).
        """
        return self.add_element("internal_mesh", ring, planet, name=name, **fields)

    def add_pin(
        self,
        carrier: str,
        planet: str,
        *,
        angle: float,
        kr: float,
        kt: float,
        cr: float = 0.0,
        ct: float = 0.0,
        name: str | None = None,
        kz: float = 0.0,
        ktilt: float = 0.0,
        cz: float = 0.0,
        ctilt: float = 0.0,
    ) -> str:
        """Add a planet pin: radial (``kr``) and tangential (``kt``) springs from the
        carrier point at ``angle`` (degrees) on its pin circle to the planet's centre.

        Parameters
        ----------
        carrier : str
            The carrier (a ``carrier`` body; its ``radius`` is the pin circle's).
        planet : str
            The planet gear the pin carries.
        angle : float
            The pin's angle psi on the pin circle, degrees, from the global x axis.
        kr, kt : float
            Radial and tangential stiffness, force/length in the train's units
            (N/m in SI), > 0; they may differ (an anisotropic pin).
        cr, ct : float, optional
            Radial and tangential damping, force*time/length (N s/m in SI), >= 0;
            default 0.
        name : str, optional
            Unique element name; default ``"carrier-planet"``.
        kz, ktilt, cz, ctilt : float, optional
            3-D trains: the pin's axial stiffness (force/length) and its tilting
            stiffness about the radial and tangential axes (torque/angle), with their
            dampings; default 0. The planar model reads none of them.

        Returns
        -------
        str
            The element's name (default ``"carrier-planet"``).
        """
        return self.add_element(
            "pin", carrier, planet, name=name, angle=angle, kr=kr, kt=kt, cr=cr, ct=ct,
            kz=kz, ktilt=ktilt, cz=cz, ctilt=ctilt,
        )  # fmt: skip

    def add_torsion(
        self,
        body: str,
        to: str = GROUND,
        *,
        stiffness: float,
        damping: float = 0.0,
        name: str | None = None,
    ) -> str:
        """Add a torsional support of ``body``'s rotation to ground (or to ``to``).

        Parameters
        ----------
        body : str
            The body whose rotation ``theta`` is supported.
        to : str, optional
            What supports it: another body, or :data:`GROUND` (default).
        stiffness : float
            Torsional stiffness, torque/angle in the train's units (N m/rad in SI), > 0.
        damping : float, optional
            Torsional damping, torque*time/angle (N m s/rad in SI), >= 0; default 0.
        name : str, optional
            Unique element name; default ``"body.torsion"``.

        Returns
        -------
        str
            The element's name (default ``"body.torsion"``).
        """
        return self.add_element(
            "torsion", body, to, name=name, stiffness=stiffness, damping=damping
        )

    def _supported(self, kind: str, name: str, bearing, torsion, **fields) -> None:
        """A body with its inline bearing and torsional support (the add_* shorthands)."""
        self.add_body(kind, name, inline={"bearing": bearing, "torsion": torsion}, **fields)

    def add_inertia(self, name: str, *, inertia: float, torque_orders: dict | None = None) -> None:
        """Add a rotational inertia (motor, load, flywheel) with the single DOF ``name.theta``.

        Parameters
        ----------
        name : str
            Unique node name.
        inertia : float
            Polar mass moment of inertia, > 0, in the train's units (kg m^2 in SI).
        torque_orders : dict, optional
            Its torque ripple at orders of its own shaft speed,
            ``{"order": [k, ...], "amplitude": [...], "phase": [degrees, ...]}``
            (:mod:`geartrain.analysis.orders`); the run-up excites it. Default None:
            no ripple.
        """
        self.add_body("inertia", name, inertia=inertia, torque_orders=torque_orders)

    def add_mesh(
        self,
        driver: str,
        driven: str,
        *,
        stiffness: float | str,
        ste: float = 0.0,
        friction: float = 0.0,
        angle: float | None = None,
        damping: float = 0.0,
        arm_driver: float = 0.0,
        arm_driven: float = 0.0,
        phase: float = 0.0,
        name: str | None = None,
        center_distance: float | None = None,
        driver_sense: int | None = None,
        variation: dict | None = None,
        ste_orders: dict | None = None,
        load: float | None = None,
        misalignment: float | str | None = None,
        helix: float | None = None,
        face_width: float | None = None,
    ) -> None:
        """Add a mesh from ``driver`` to ``driven``.

        The line of action depends on which flank carries the load, so driver and
        driven are not interchangeable: ``angle`` (psi, degrees, in the train's global
        frame) is the direction of the LOA from driver to driven.

        Parameters
        ----------
        stiffness : float, "rigid" or "iso6336"
            Time-averaged mesh stiffness, > 0; ``"rigid"`` a constraint; ``"iso6336"``
            the ISO 6336-1 (method B) mean mesh stiffness ``c_gamma_alpha b`` from both
            gears' design data (:func:`geartrain.geometry.iso6336`); :meth:`derived`
            then gives its contact ratio ``eps_alpha``.
        center_distance : float, optional
            With ``stiffness="iso6336"``: the working centre distance, m (default: the
            zero-backlash distance of the gears' profile shifts).
        ste : float
            Static transmission error amplitude epsilon, >= 0.
        friction : float
            Sliding friction coefficient mu, >= 0.
        driver : str
            The driving gear: the LOA runs from it to ``driven``.
        driven : str
            The driven gear.
        angle : float, optional
            LOA angle psi in degrees (default 0: LOA along global x, as in the
            thesis). Between two gears with a ``position``, the default is the angle
            from their centres (``docs/theory.md``, *Gear geometry*); an explicit
            angle must then agree with it (1e-6 degrees).
        driver_sense : {+1, -1}, optional
            With positioned gears: the driver's sense of rotation, +1 (default)
            counter-clockwise seen from +z (geartrain's positive theta), -1
            clockwise; it selects the loaded flank, the one a rotation of the driver
            in that sense closes. Without it, a train with a declared drive
            (:meth:`set_drive`) takes it from the kinematics.
        load : float or str, optional
            With ``stiffness="iso6336"``: ``F_t K_A / b``, a force per face width (a
            bare number in the train's system: N/m in SI, N/mm in mm-N-s; ``"50
            N/mm"`` in any); below 100 N/mm, ISO's light-load factor
            ``(F_t K_A / b / 100 N/mm)^0.25`` reduces the stiffness.
        damping : float
            Mesh damping coefficient c_m, >= 0 (element damping; see docs).
        arm_driver, arm_driven : float
            Signed moment arms of the friction force about each gear's axis.
        phase : float
            Mesh phase: the fraction of a mesh cycle by which this mesh's STE lags
            (planetary sets; see :class:`~geartrain.analysis.excitation.Excitation`).
        name : str, optional
            Element name; defaults to ``"driver-driven"``.
        variation : dict, optional
            The stiffness over a mesh cycle, relative to the mean ``stiffness``
            (:mod:`geartrain.quantities.variation`), e.g. ``{"model": "rectangular",
            "contact_ratio": 1.6, "ratio": 1.5}``; only time-varying analyses read it.
        ste_orders : dict, optional
            The STE as a series in mesh orders, ``{"amplitude": [a_1, a_2, ...],
            "phase": [degrees, ...]}`` (:mod:`geartrain.analysis.orders`), in place of
            ``ste`` (which must then be 0).
        misalignment : float or str, optional
            f_ma, a length (signed; positive loads the face's ``y = 0`` end), read by
            the loaded tooth contact analysis (:func:`geartrain.contact`).
        helix, face_width : float, optional
            3-D trains (``docs/three_d.md``): the signed base helix angle (degrees;
            the tooth normal along which the DTE is measured has the axial part
            ``sin(helix)`` along +z) and the face width in contact (the contact's
            tilting stiffness); default from the gears' design data (``helix`` minus
            the driver's base helix angle, ``helix_angle > 0`` right hand), else 0.
            The planar model reads neither.
        """
        self.add_element(
            "mesh",
            driver,
            driven,
            name=name,
            stiffness=stiffness,
            ste=ste,
            friction=friction,
            angle=angle,
            damping=damping,
            arm_driver=arm_driver,
            arm_driven=arm_driven,
            phase=phase,
            center_distance=center_distance,
            driver_sense=driver_sense,
            variation=variation,
            ste_orders=ste_orders,
            load=load,
            misalignment=misalignment,
            helix=helix,
            face_width=face_width,
        )

    def add_shaft(
        self,
        a: str,
        b: str = GROUND,
        *,
        stiffness: float,
        damping: float = 0.0,
        name: str | None = None,
    ) -> None:
        """Add a torsional shaft between coaxial bodies ``a`` and ``b``.

        Parameters
        ----------
        a : str
            The body at its first end.
        b : str, optional
            The body at its second end; default :data:`GROUND`: a shaft clamped at
            one end.
        stiffness : float or "rigid"
            Torsional stiffness, torque/angle in the train's units (N m/rad in SI),
            > 0; ``"rigid"`` makes it a rigid coupling (a constraint).
        damping : float, optional
            Torsional damping, torque*time/angle (N m s/rad in SI), >= 0; default 0.
        name : str, optional
            Unique element name; default ``"a=b"``.
        """
        self.add_element("shaft", a, b, name=name, stiffness=stiffness, damping=damping)

    def add_bearing(
        self,
        body: str,
        to: str = GROUND,
        *,
        kx: float | None = None,
        ky: float | None = None,
        cx: float | None = None,
        cy: float | None = None,
        name: str | None = None,
        **more: Any,
    ) -> None:
        """Add a bearing supporting ``body`` in x and y, on ground or on body ``to``.

        Parameters
        ----------
        body : str
            The body supported (its ``x`` and ``y``).
        to : str, optional
            What supports it: another body (a planet on its carrier), or
            :data:`GROUND` (default).
        kx, ky : float
            Stiffness along global x and y, force/length in the train's units (N/m
            in SI), > 0.
        cx, cy : float, optional
            Damping along x and y, force*time/length (N s/m in SI), >= 0; default
            (None) 0.
        name : str, optional
            Unique element name; default the body's name (one bearing to ground per
            body).
        **more
            3-D trains (``docs/three_d.md``): ``kz`` (axial), ``ktx``, ``kty``
            (moment stiffness about x and y), their dampings ``cz``, ``ctx``, ``cty``,
            the couplings ``kxy``, ``kxz`` ... ``ktxty`` (and ``cxy`` ...), or the
            whole symmetric 5 x 5 ``matrix`` over ``(x, y, z, theta_x, theta_y)``
            (and ``damping_matrix``) in place of ``kx``, ``ky`` and the rest.
        """
        self.add_element("bearing", body, to, name=name, kx=kx, ky=ky, cx=cx, cy=cy, **more)

    def add_joint(
        self,
        body: str,
        on: str,
        *,
        stiffness: float | str = "rigid",
        rotational_stiffness: float = 0.0,
        name: str | None = None,
    ) -> str:
        """Join ``body`` to ``on`` at one point (``docs/three_d.md``): a gear on a beam
        node, two bodies on one hub.

        Parameters
        ----------
        body, on : str
            The two bodies (each with the coordinates ``x, y, theta``; in a 3-D train
            ``x, y, z, theta_x, theta_y, theta``).
        stiffness : float or "rigid", optional
            ``"rigid"`` (default): they move as one, every shared coordinate held equal
            (a constraint, eliminated exactly); a number: the stiffness of every
            translation, force/length.
        rotational_stiffness : float, optional
            With a numeric ``stiffness``: the stiffness about every axis, torque/angle
            (0: free to turn and tilt).
        name : str, optional
            Unique element name; default ``"body@on"``.

        Returns
        -------
        str
            The element's name.
        """
        return self.add_element(
            "joint", body, on, name=name, stiffness=stiffness,
            rotational_stiffness=rotational_stiffness,
        )  # fmt: skip

    # -- beam shafts in 3-D trains (geartrain.model.beam_shafts) --
    def add_beam(self, name: str, *, material, sections, shear: str = "cowper", stations=(),
                 damping=None):  # fmt: skip
        """Add a beam shaft of Timoshenko sections (``docs/three_d.md``, *Beam shafts*).

        Parameters
        ----------
        name : str
            The beam's name; its nodes are ``name.n0, name.n1, ...`` (``n0`` at z = 0).
        material : dict
            ``youngs_modulus``, ``shear_modulus``, ``density``.
        sections : list of dict
            ``length``, ``outer_diameter``, optional ``inner_diameter`` each.
        shear : {"cowper", "hutchinson"}, optional
            Shear coefficient formula.
        stations : list, optional
            Positions inside sections (``"0.35 m"``) that become nodes ``name.s0 ...``
            (a body's ``at`` at such a position makes one too).
        damping : dict, optional
            Material damping, ``{"beta": ...}`` (s) or ``{"loss_factor": eta, "at_hz":
            f}`` (``docs/three_d.md``, *Beam material damping*).

        Returns
        -------
        tuple of str
            The node names, along the axis.
        """
        return _beams.add_beam(
            self, name, material=material, sections=sections, shear=shear, stations=stations,
            damping=damping,
        )  # fmt: skip

    def add_disk(self, name: str, *, at: str, mass: float, inertia: float,
                 diametral_inertia: float = 0.0, unbalance: Any = 0.0,
                 unbalance_phase: Any = 0.0) -> None:  # fmt: skip
        """Add a rigid disk on a beam node.

        Parameters
        ----------
        name : str
        at : str
            A beam node (``"s.n2"``) or a station (``"s:0.5 m"``).
        mass, inertia, diametral_inertia : float
            Mass, polar inertia (about the axis) and diametral inertia.
        unbalance, unbalance_phase : float or str, optional
            Static unbalance ``m e`` (``"5 g mm"``; default 0: none) and its angle at
            t = 0 (degrees from +x towards +y): a 1x source of the run-up.
        """
        self.add_body("disk", name, mass=mass, inertia=inertia,
                      diametral_inertia=diametral_inertia, unbalance=unbalance,
                      unbalance_phase=unbalance_phase)  # fmt: skip
        try:
            _beams.place(self, name, at)
        except Exception:
            self._graph.remove_node(name)
            raise

    def place(self, body: str, at: str) -> str:
        """Put ``body`` (a gear, a disk) on a beam node by a rigid joint (``at``).

        Parameters
        ----------
        body : str
        at : str
            A beam node (``"s.n3"``) or a station (``"s:0.35 m"``).

        Returns
        -------
        str
            The joint's name.
        """
        return _beams.place(self, body, at)

    def add_planetary(self, name: str, **spec):
        """Add a planetary set (sun, ring, carrier, planets, their meshes and pins).

        Parameters
        ----------
        name : str
            The set's name, the prefix of what it builds (``"name.sun"`` ...).
        **spec
            The keywords of :func:`geartrain.model.planetary.add_planetary` after
            ``name`` (``planets``, ``sun``, ``ring``, ``carrier``, ``mesh``, ...).

        Returns
        -------
        PlanetarySet
            The names of what was built, the planet angles and mesh phases.
        """

        return add_planetary(self, name, **spec)

    @property
    def gears(self) -> list[str]:
        """Gear node names, in insertion order."""
        return self.bodies_of("gear")

    @property
    def inertias(self) -> list[str]:
        """Inertia node names, in insertion order."""
        return self.bodies_of("inertia")

    @property
    def meshes(self) -> list[str]:
        """Mesh names."""
        return self.names_of("mesh")

    @property
    def shafts(self) -> list[str]:
        """Shaft names."""
        return self.names_of("shaft")

    @property
    def bearings(self) -> list[str]:
        """Bearing names."""
        return self.names_of("bearing")

    def iter_meshes(self) -> Iterator[tuple[str, str, dict]]:
        """Iterate over the meshes.

        Returns
        -------
        iterator of (str, str, dict)
            ``(driver, driven, attributes)`` of every mesh, in graph order.
        """
        return iter([(*e.ends, e.attrs) for e in self.elements("mesh")])

    def iter_shafts(self) -> Iterator[tuple[str, str, dict]]:
        """Iterate over the shafts.

        Returns
        -------
        iterator of (str, str, dict)
            ``(a, b, attributes)`` of every shaft, in graph order.
        """
        return iter([(*e.ends, e.attrs) for e in self.elements("shaft")])

    def support(self, body: str):
        """A body's inline support as the train file writes it.

        Parameters
        ----------
        body : str
            A body's name.

        Returns
        -------
        dict, "rigid" or None
            The field dict of its bearing to ground named after it, ``"rigid"`` if
            its centre is fixed, else None.
        """
        sk = inline_kind("bearing")
        if self.body(body).get("fixed") == tuple(self.form_of(sk.name).coords[0]):
            return "rigid"
        e = self.inline_element(body, sk)
        if e is None:
            return None
        # the planar fields always, the 3-D ones (kz, ktx ... couplings) where given
        return {
            f.name: e.attrs[f.name]
            for f in sk.fields
            if f.name in PLANAR_SUPPORT or e.attrs[f.name] != f.default
        }

    def scale_bearings(self, factor: float) -> None:
        """Multiply every bearing stiffness in place.

        Parameters
        ----------
        factor : float
            The factor, > 0 and finite.
        """
        self.scale("bearing", factor)
