// graspkit view: draws the scene data that `graspkit view` wrote into this page (the JSON in
// #graspkit-view-data; apps/graspkit/view/ builds it) with three.js r111. Object frame O, metres,
// z up. Everything shown is computed by graspkit; this script only makes the glyphs.
//
// Test hook: window.graspkitView = {ready, kind, errors: [...], views: [counts per pane],
// compare: {...}, run: {...}, selectCell(i, pane), setFrame(k)}; when ready it also logs one
// line "graspkit-view ready {json}" to the console.
(function () {
  'use strict';
  const hook = (window.graspkitView = { ready: false, kind: null, errors: [], views: [] });
  window.addEventListener('error', (e) => hook.errors.push(String(e.message || e)));
  window.addEventListener('unhandledrejection', (e) => hook.errors.push(String(e.reason)));
  const consoleError = console.error.bind(console);
  console.error = function (...args) {
    hook.errors.push(args.map(String).join(' '));
    consoleError(...args);
  };

  const COLORS = {
    object: 0x8fa9c8, objectEdge: 0x3d5577, plane: 0xe9ebee, link: 0x7c8794, palm: 0x5b6573,
    tip: 0xf0a030, contact: 0xd62728, normal: 0x2ca02c, force: 0x1f4fd6, cone: 0x9467bd,
    torsion: 0xc2188b, deformation: 0x111111, stick: 0x2ca02c, slip: 0xd62728, free: 0x999999,
  };
  const V = (a) => new THREE.Vector3(a[0], a[1], a[2]);
  const isVec = (a) => Array.isArray(a) && a.length === 3 && a.every((x) => typeof x === 'number');

  function el(tag, attrs, text) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    if (text !== undefined) e.textContent = text;
    return e;
  }

  // A text label that always faces the camera; size in metres (height of the text).
  function label(text, position, size) {
    const canvas = document.createElement('canvas');
    const ctx = canvas.getContext('2d');
    const px = 48;
    ctx.font = `${px}px sans-serif`;
    canvas.width = Math.ceil(ctx.measureText(text).width) + 8;
    canvas.height = px + 12;
    ctx.font = `${px}px sans-serif`;
    ctx.fillStyle = '#1d232b';
    ctx.textBaseline = 'middle';
    ctx.fillText(text, 4, canvas.height / 2);
    const texture = new THREE.CanvasTexture(canvas);
    texture.minFilter = THREE.LinearFilter;
    const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, depthTest: false }));
    sprite.scale.set((size * canvas.width) / canvas.height, size, 1);
    sprite.position.copy(position);
    sprite.renderOrder = 10;
    return sprite;
  }

  // A cylinder of radius r from a to b (three's cylinders run along y).
  function rod(a, b, r, material) {
    const axis = new THREE.Vector3().subVectors(b, a);
    const mesh = new THREE.Mesh(new THREE.CylinderGeometry(r, r, Math.max(axis.length(), 1e-9), 20), material);
    mesh.position.copy(a).addScaledVector(axis, 0.5);
    if (axis.length() > 0) mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis.clone().normalize());
    return mesh;
  }

  function matrixFrom12(m) {
    return new THREE.Matrix4().set(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10], m[11], 0, 0, 0, 1);
  }

  // One 3-D pane: renderer, camera, orbit controls and the scene of one plan.
  class View {
    constructor(container, tagText) {
      this.container = container;
      this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
      this.renderer.setPixelRatio(window.devicePixelRatio || 1);
      this.renderer.setClearColor(0xffffff);
      container.appendChild(this.renderer.domElement);
      this.camera = new THREE.PerspectiveCamera(40, 1, 1e-4, 10);
      this.camera.up.set(0, 0, 1);
      this.controls = new THREE.OrbitControls(this.camera, this.renderer.domElement);
      this.controls.addEventListener('change', () => this.render());
      this.legend = container.appendChild(el('div', { class: 'legend' }));
      if (tagText) container.appendChild(el('div', { class: 'tag' }, tagText));
      this.scene = null;
      this.resize();
    }

    resize() {
      const w = this.container.clientWidth || 640, h = this.container.clientHeight || 480;
      this.renderer.setSize(w, h);
      this.camera.aspect = w / h;
      this.camera.updateProjectionMatrix();
      this.render();
    }

    render() {
      if (this.scene) this.renderer.render(this.scene, this.camera);
    }

    // Builds the scene of plan `plan` (plan_scene.cpp); keeps the camera when `keepCamera`.
    show(plan, keepCamera) {
      this.resize();
      const scene = new THREE.Scene();
      scene.add(new THREE.AmbientLight(0xffffff, 0.55));
      const sun = new THREE.DirectionalLight(0xffffff, 0.6);
      sun.position.set(0.5, -0.8, 1.2);
      scene.add(sun);
      const counts = { meshes: 0, arrows: 0, forces: 0, normals: 0, cones: 0, sectors: 0, torsion: 0,
                       tips: 0, links: 0, contacts: 0, deformation: 0, object: 0, labels: 0 };
      this.counts = counts;
      this.groups = { object: new THREE.Group(), hand: new THREE.Group(), cones: new THREE.Group(),
                      forces: new THREE.Group(), labels: new THREE.Group(), world: new THREE.Group() };
      // The object and what is fixed to it move together during a run.
      const objectFrame = new THREE.Group();
      objectFrame.add(this.groups.object, this.groups.cones, this.groups.forces, this.groups.labels);
      scene.add(objectFrame, this.groups.hand, this.groups.world);
      this.objectFrame = objectFrame;
      this.plan = plan;
      const size = plan.size_m || 0.05;
      this.buildObject(plan, size);
      this.buildContacts(plan, size);
      this.buildHand(plan);
      this.buildHelpers(plan, size);
      scene.traverse((o) => { if (o.isMesh) counts.meshes += 1; });
      this.scene = scene;
      this.applyOptions();
      if (!keepCamera) this.frameCamera();
      this.render();
      return counts;
    }

    buildObject(plan, size) {
      const o = plan.object || {};
      const transparent = new THREE.MeshPhongMaterial({ color: COLORS.object, transparent: true, opacity: 0.4,
                                                        side: THREE.DoubleSide, depthWrite: false });
      this.objectMaterial = transparent;
      let geometry = null;
      if (o.mesh && o.mesh.vertices && o.mesh.vertices.length) {
        geometry = new THREE.BufferGeometry();
        geometry.setAttribute('position', new THREE.Float32BufferAttribute(o.mesh.vertices, 3));
        geometry.setIndex(o.mesh.triangles);
        geometry.computeVertexNormals();
      } else if (Array.isArray(o.polygon) && o.polygon.length >= 3) {
        const shape = new THREE.Shape(o.polygon.map((p) => new THREE.Vector2(p[0], p[1])));
        geometry = new THREE.ExtrudeGeometry(shape, { depth: o.height || size, bevelEnabled: false });
      }
      if (geometry) {
        const mesh = new THREE.Mesh(geometry, transparent);
        mesh.renderOrder = 5;
        this.groups.object.add(mesh);
        const edges = new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 25),
                                             new THREE.LineBasicMaterial({ color: COLORS.objectEdge }));
        this.groups.object.add(edges);
        this.counts.object = 1;
      }
    }

    buildContacts(plan, size) {
      const r = plan.fingertip_radius || 0.012;
      const mu = typeof plan.friction === 'number' ? plan.friction : 0.5;
      const alpha = Math.atan(mu);
      const spatial = plan.model === 'spatial';
      const scale = plan.force_scale_m_per_n || 0.01;
      const coneLength = 1.6 * r;
      const contactMaterial = new THREE.MeshPhongMaterial({ color: COLORS.contact });
      const coneMaterial = new THREE.MeshBasicMaterial({ color: COLORS.cone, transparent: true, opacity: 0.45,
                                                         side: THREE.DoubleSide, depthWrite: false });
      this.contactDots = [];
      for (const c of plan.contacts || []) {
        if (!isVec(c.p)) continue;
        const p = V(c.p);
        const dot = new THREE.Mesh(new THREE.SphereGeometry(Math.max(0.08 * r, 6e-4), 16, 12), contactMaterial.clone());
        dot.position.copy(p);
        this.groups.object.add(dot);
        this.contactDots.push(dot);
        this.counts.contacts += 1;
        const n = isVec(c.n) && V(c.n).length() > 0 ? V(c.n).normalize() : null;
        if (n) {
          // The inward normal, drawn outside the object and ending at the contact.
          const length = 0.8 * r;
          this.groups.forces.add(new THREE.ArrowHelper(n, p.clone().addScaledVector(n, -length), length,
                                                       COLORS.normal, 0.25 * length, 0.12 * length));
          this.counts.normals += 1;
          this.counts.arrows += 1;
          // Friction: forces inside the cone of half-angle atan(mu) about n keep the contact
          // sticking; drawn inside the object, on the side the force arrows point to.
          const out = n.clone();
          if (spatial) {
            const geometry = new THREE.ConeGeometry(coneLength * Math.tan(alpha), coneLength, 32, 1, true);
            geometry.translate(0, -coneLength / 2, 0);  // apex at the origin, opening along -y
            const cone = new THREE.Mesh(geometry, coneMaterial);
            cone.quaternion.setFromUnitVectors(new THREE.Vector3(0, -1, 0), out);
            cone.position.copy(p);
            this.groups.cones.add(cone);
            this.counts.cones += 1;
          } else {
            const start = Math.atan2(out.y, out.x) - alpha;
            const sector = new THREE.Mesh(new THREE.CircleGeometry(coneLength, 32, start, 2 * alpha), coneMaterial);
            sector.position.copy(p);
            this.groups.cones.add(sector);
            this.counts.sectors += 1;
          }
          if (typeof c.dr === 'number' && c.dr > 0) {
            // dr_i: how far the undeformed fingertip would reach past the contact, along n.
            this.groups.object.add(rod(p, p.clone().addScaledVector(n, c.dr), Math.max(0.03 * r, 3e-4),
                                       new THREE.MeshBasicMaterial({ color: COLORS.deformation })));
            this.counts.deformation += 1;
          }
          if (typeof c.torsion === 'number' && Math.abs(c.torsion) > 1e-12) {
            this.groups.forces.add(this.torsionArc(p, n, c.torsion, 0.45 * r));
            this.counts.torsion += 1;
          }
        }
        if (isVec(c.f) && V(c.f).length() > 0) {
          const f = V(c.f), length = f.length() * scale;
          // The force the fingertip applies on the object, from the contact into the object
          // (the fingertip on the other side would hide it).
          this.groups.forces.add(new THREE.ArrowHelper(f.clone().normalize(), p.clone(),
                                                       length, COLORS.force, Math.min(0.3 * length, 0.35 * r),
                                                       Math.min(0.15 * length, 0.2 * r)));
          this.counts.forces += 1;
          this.counts.arrows += 1;
        }
        this.groups.labels.add(label(`P${c.finger}`, p.clone().add(new THREE.Vector3(0, 0, 0.7 * r)), 0.6 * r));
        this.counts.labels += 1;
      }
    }

    // Torsion about the normal: an arc of 3/4 turn with a head showing the sense.
    torsionArc(p, n, torsion, radius) {
      const group = new THREE.Group();
      const u = new THREE.Vector3(1, 0, 0);
      if (Math.abs(u.dot(n)) > 0.9) u.set(0, 1, 0);
      u.addScaledVector(n, -u.dot(n)).normalize();
      const w = new THREE.Vector3().crossVectors(n, u);
      const sense = torsion > 0 ? 1 : -1;
      const points = [];
      for (let k = 0; k <= 36; ++k) {
        const a = sense * (k / 36) * 1.5 * Math.PI;
        points.push(p.clone().addScaledVector(u, radius * Math.cos(a)).addScaledVector(w, radius * Math.sin(a)));
      }
      const material = new THREE.LineBasicMaterial({ color: COLORS.torsion });
      group.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(points), material));
      const end = points[points.length - 1], before = points[points.length - 2];
      const head = new THREE.Mesh(new THREE.ConeGeometry(0.18 * radius, 0.5 * radius, 12),
                                  new THREE.MeshBasicMaterial({ color: COLORS.torsion }));
      head.position.copy(end);
      head.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), end.clone().sub(before).normalize());
      group.add(head);
      return group;
    }

    buildHand(plan) {
      const hand = plan.hand;
      this.handFrames = [];
      this.tipMeshes = [];
      const tipMaterial = new THREE.MeshPhongMaterial({ color: COLORS.tip, transparent: true, opacity: 0.55,
                                                        depthWrite: false });
      const linkMaterial = new THREE.MeshPhongMaterial({ color: COLORS.link, transparent: true, opacity: 0.8 });
      const palmMaterial = new THREE.MeshPhongMaterial({ color: COLORS.palm, transparent: true, opacity: 0.85 });
      if (hand && Array.isArray(hand.frames)) {
        for (const m of hand.frames) {
          const g = new THREE.Group();
          g.matrixAutoUpdate = false;
          g.matrix.copy(matrixFrom12(m));
          this.groups.hand.add(g);
          this.handFrames.push(g);
        }
        for (const s of hand.shapes || []) {
          const frame = this.handFrames[s.frame];
          if (!frame) continue;
          const material = s.frame === 0 ? palmMaterial : linkMaterial;
          let mesh = null;
          if (s.kind === 'cylinder') mesh = rod(V(s.a), V(s.b), s.radius, material);
          if (s.kind === 'sphere') {
            mesh = new THREE.Mesh(new THREE.SphereGeometry(s.radius, 20, 14), material);
            mesh.position.copy(V(s.c));
          }
          if (s.kind === 'box') {
            mesh = new THREE.Mesh(new THREE.BoxGeometry(2 * s.half[0], 2 * s.half[1], 2 * s.half[2]), material);
            mesh.matrixAutoUpdate = false;
            mesh.matrix.copy(matrixFrom12(s.pose));
          }
          if (mesh) {
            frame.add(mesh);
            this.counts.links += 1;
          }
        }
        for (const t of hand.tips || []) {
          const frame = this.handFrames[t.frame];
          if (!frame) continue;
          const tip = new THREE.Mesh(new THREE.SphereGeometry(t.radius, 28, 20), tipMaterial);
          tip.position.copy(V(t.c));
          frame.add(tip);
          this.tipMeshes.push(tip);
          this.counts.tips += 1;
        }
        return;
      }
      if (hand && Array.isArray(hand.chains)) {
        // No hand model: the plan's joint chains as rods, the last point the fingertip centre.
        for (const chain of hand.chains) {
          const pts = chain.filter(isVec).map(V);
          for (let k = 0; k + 1 < pts.length; ++k) {
            this.groups.hand.add(rod(pts[k], pts[k + 1], 0.004, linkMaterial));
            this.counts.links += 1;
          }
          if (pts.length) {
            const tip = new THREE.Mesh(new THREE.SphereGeometry(hand.tip_radius || 0.012, 28, 20), tipMaterial);
            tip.position.copy(pts[pts.length - 1]);
            this.groups.hand.add(tip);
            this.tipMeshes.push(tip);
            this.counts.tips += 1;
          }
        }
        return;
      }
      // No hand at all (a planner-only problem): the fingertips at their targets.
      for (const c of plan.contacts || []) {
        if (!isVec(c.target)) continue;
        const tip = new THREE.Mesh(new THREE.SphereGeometry(plan.fingertip_radius || 0.012, 28, 20), tipMaterial);
        tip.position.copy(V(c.target));
        this.groups.hand.add(tip);
        this.tipMeshes.push(tip);
        this.counts.tips += 1;
      }
    }

    buildHelpers(plan, size) {
      const world = this.groups.world;
      // The support plane z = 0 (the table the object stands on), with a 10 mm grid.
      const extent = Math.max(0.2, 4 * size);
      const plane = new THREE.Mesh(new THREE.PlaneGeometry(extent, extent),
                                   new THREE.MeshBasicMaterial({ color: COLORS.plane, side: THREE.DoubleSide,
                                                                 transparent: true, opacity: 0.8, depthWrite: false }));
      plane.position.z = -1e-4;
      world.add(plane);
      const grid = new THREE.GridHelper(extent, Math.round(extent / 0.01), 0xc9ced6, 0xdde1e6);
      grid.rotation.x = Math.PI / 2;
      world.add(grid);
      const axes = new THREE.AxesHelper(0.6 * size);
      axes.renderOrder = 8;
      world.add(axes);
      world.add(label('x', new THREE.Vector3(0.65 * size, 0, 0), 0.06 * size));
      world.add(label('y', new THREE.Vector3(0, 0.65 * size, 0), 0.06 * size));
      world.add(label('z', new THREE.Vector3(0, 0, 0.65 * size), 0.06 * size));
      // Scale bar: a round length along x, beside the object on the table.
      const bar = [0.005, 0.01, 0.02, 0.05, 0.1].reduce((best, l) => (l <= 0.5 * size ? l : best), 0.005);
      const y0 = -0.75 * size, x0 = -0.5 * size;
      const barMaterial = new THREE.MeshBasicMaterial({ color: 0x1d232b });
      world.add(rod(new THREE.Vector3(x0, y0, 1e-4), new THREE.Vector3(x0 + bar, y0, 1e-4), 0.0006, barMaterial));
      world.add(label(`${Math.round(bar * 1000)} mm`, new THREE.Vector3(x0 + bar / 2, y0 - 0.05 * size, 1e-3), 0.06 * size));
      const mu = typeof plan.friction === 'number' ? plan.friction : 0.5;
      const scale = plan.force_scale_m_per_n || 0.01;
      this.legend.innerHTML = '';
      const lines = [
        `force arrows (blue): ${+(scale * 1000).toPrecision(3)} mm = 1 N`,
        `${plan.model === 'spatial' ? 'friction cones' : 'friction sectors'} (violet): half-angle atan(mu) = ` +
          `${(Math.atan(mu) * 180 / Math.PI).toFixed(1)} deg (mu = ${mu})`,
        'normals green (ending at the contact), contacts red, fingertips orange (radius r), dr_i black, torsion magenta',
        `grid 10 mm; scale bar ${Math.round(bar * 1000)} mm`,
      ];
      for (const line of lines) this.legend.appendChild(el('div', {}, line));
    }

    frameCamera() {
      this.scene.updateMatrixWorld(true);
      const box = new THREE.Box3();
      box.expandByObject(this.objectFrame);
      box.expandByObject(this.groups.hand);
      if (box.isEmpty()) box.set(new THREE.Vector3(-0.05, -0.05, 0), new THREE.Vector3(0.05, 0.05, 0.1));
      // Look at the object (where the contacts are) from the widest gap between the contacts'
      // azimuths, so that no finger stands in front of the grasp, 30 deg above the horizon; the
      // object fills most of the view (the palm may leave it: zoom out to see it).
      const objectBox = new THREE.Box3().expandByObject(this.groups.object);
      const center = (objectBox.isEmpty() ? box : objectBox).getCenter(new THREE.Vector3());
      const radius = (objectBox.isEmpty() ? box : objectBox).getBoundingSphere(new THREE.Sphere()).radius;
      const contacts = (this.plan.contacts || []).filter((c) => isVec(c.p));
      if (contacts.length) center.z = contacts.reduce((z, c) => z + c.p[2], 0) / contacts.length;
      const azimuths = contacts.map((c) => Math.atan2(c.p[1] - center.y, c.p[0] - center.x)).sort((x, y) => x - y);
      let azimuth = -1.0;
      for (let k = 0, widest = -1; k < azimuths.length; ++k) {
        const next = k + 1 < azimuths.length ? azimuths[k + 1] : azimuths[0] + 2 * Math.PI;
        if (next - azimuths[k] > widest) { widest = next - azimuths[k]; azimuth = (azimuths[k] + next) / 2; }
      }
      const elevation = (30 * Math.PI) / 180;
      const dir = new THREE.Vector3(Math.cos(azimuth) * Math.cos(elevation), Math.sin(azimuth) * Math.cos(elevation),
                                    Math.sin(elevation));
      const distance = (2.1 * radius) / Math.sin((this.camera.fov * Math.PI) / 360);
      const sphere = { center };
      this.controls.target.copy(sphere.center);
      this.camera.position.copy(sphere.center).addScaledVector(dir, distance);
      this.camera.near = distance / 100;
      this.camera.far = distance * 100;
      this.camera.updateProjectionMatrix();
      this.controls.update();
    }

    applyOptions() {
      if (!this.groups) return;
      const on = (id) => document.getElementById(id).checked;
      this.objectMaterial.opacity = on('opt-transparent') ? 0.4 : 1.0;
      this.objectMaterial.transparent = on('opt-transparent');
      this.objectMaterial.depthWrite = !on('opt-transparent');
      this.objectMaterial.needsUpdate = true;
      this.groups.hand.visible = on('opt-hand');
      this.groups.cones.visible = on('opt-cones');
      this.groups.forces.visible = on('opt-forces');
      this.groups.labels.visible = on('opt-labels');
      this.render();
    }

    // A run frame: object pose [x, y, z, roll, pitch, yaw] (R = Rz Ry Rx), hand frames or tips,
    // contact modes (0 free, 1 stick, 2 slip).
    pose(objectPose, handFrames, tips, modes) {
      if (objectPose) {
        this.objectFrame.position.set(objectPose[0], objectPose[1], objectPose[2]);
        this.objectFrame.rotation.set(objectPose[3], objectPose[4], objectPose[5], 'ZYX');
      }
      if (handFrames) handFrames.forEach((m, k) => this.handFrames[k] && this.handFrames[k].matrix.copy(matrixFrom12(m)));
      if (tips) tips.forEach((p, k) => this.tipMeshes[k] && this.tipMeshes[k].position.copy(V(p)));
      if (modes) {
        modes.forEach((m, k) => {
          const dot = this.contactDots[k];
          if (dot) dot.material.color.setHex(m === 2 ? COLORS.slip : m === 1 ? COLORS.stick : COLORS.free);
        });
      }
      this.render();
    }
  }

  function renderPanel(panel, plan) {
    panel.innerHTML = '';
    if (!plan) return;
    if (!plan.feasible) panel.appendChild(el('div', { class: 'infeasible' }, 'infeasible plan'));
    if (plan.notes && plan.notes.length) {
      const notes = panel.appendChild(el('div', { class: 'notes' }));
      for (const n of plan.notes) notes.appendChild(el('div', {}, n));
    }
    for (const section of plan.panel || []) {
      panel.appendChild(el('h3', {}, section.title));
      const table = panel.appendChild(el('table'));
      if (section.header) {
        const tr = table.appendChild(el('tr'));
        for (const h of section.header) tr.appendChild(el('th', {}, h));
      }
      for (const row of section.rows || section.table || []) {
        const tr = table.appendChild(el('tr'));
        for (const cell of row) tr.appendChild(el('td', {}, cell));
      }
    }
  }

  function makePane(parent, tagText, stacked) {
    const pane = parent.appendChild(el('div', { class: stacked ? 'pane stacked' : 'pane' }));
    const viewport = pane.appendChild(el('div', { class: 'viewport' }));
    const panel = pane.appendChild(el('div', { class: 'panel' }));
    return { view: new View(viewport, tagText), panel };
  }

  // --- run: time slider, play/pause, plots of the object pose and the contact forces ---------
  const SERIES_COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b'];

  function plot(container, title, t, series, unit) {
    const W = 420, H = 200, L = 52, R = 10, T = 22, B = 30;
    const ns = 'http://www.w3.org/2000/svg';
    const svg = document.createElementNS(ns, 'svg');
    svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
    const add = (tag, attrs, text) => {
      const e = document.createElementNS(ns, tag);
      for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
      if (text !== undefined) e.textContent = text;
      svg.appendChild(e);
      return e;
    };
    let lo = Infinity, hi = -Infinity;
    for (const s of series) for (const v of s.values) if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    if (!Number.isFinite(lo)) { lo = 0; hi = 1; }
    if (hi - lo < 1e-12) { lo -= 0.5; hi += 0.5; }
    const t0 = t[0], t1 = t[t.length - 1] > t0 ? t[t.length - 1] : t0 + 1;
    const x = (v) => L + ((v - t0) / (t1 - t0)) * (W - L - R);
    const y = (v) => T + (1 - (v - lo) / (hi - lo)) * (H - T - B);
    add('text', { x: L, y: 14, 'font-size': 12, 'font-weight': 600 }, `${title} [${unit}]`);
    add('line', { x1: L, y1: T, x2: L, y2: H - B, stroke: '#888' });
    add('line', { x1: L, y1: H - B, x2: W - R, y2: H - B, stroke: '#888' });
    const tick = (v) => (v !== 0 && Math.abs(v) < 1e-2 ? v.toExponential(1) : String(+v.toPrecision(3)));
    for (const v of [lo, (lo + hi) / 2, hi]) {
      add('text', { x: L - 4, y: y(v) + 4, 'font-size': 10, 'text-anchor': 'end' }, tick(v));
      add('line', { x1: L, y1: y(v), x2: W - R, y2: y(v), stroke: '#eee' });
    }
    for (const v of [t0, (t0 + t1) / 2, t1]) {
      add('text', { x: x(v), y: H - B + 14, 'font-size': 10, 'text-anchor': 'middle' }, `${+v.toPrecision(3)}`);
    }
    add('text', { x: W - R, y: H - 4, 'font-size': 10, 'text-anchor': 'end' }, 't [s]');
    series.forEach((s, k) => {
      // A gap (no value) starts a new stroke.
      let d = '', pen = 'M';
      s.values.forEach((v, i) => {
        if (!Number.isFinite(v)) { pen = 'M'; return; }
        d += `${pen}${x(t[i]).toFixed(1)},${y(v).toFixed(1)}`;
        pen = 'L';
      });
      add('path', { d, fill: 'none', stroke: SERIES_COLORS[k % SERIES_COLORS.length], 'stroke-width': 1.4,
                    'stroke-dasharray': s.dashed ? '4 2' : '' });
      add('text', { x: L + 8 + k * 58, y: T + 10, 'font-size': 10, fill: SERIES_COLORS[k % SERIES_COLORS.length] }, s.name);
    });
    const cursor = add('line', { x1: L, y1: T, x2: L, y2: H - B, stroke: '#000', 'stroke-width': 1 });
    container.appendChild(svg);
    return { svg, cursor, x };
  }

  function setupRun(run, view) {
    const section = document.getElementById('run');
    section.hidden = false;
    const n = run.t.length;
    const slider = document.getElementById('time');
    const timeLabel = document.getElementById('time-label');
    const playButton = document.getElementById('play');
    slider.max = String(Math.max(0, n - 1));
    const col = (rows, k) => rows.map((r) => r[k]);
    const plots = document.getElementById('plots');
    const fingers = run.fn.length ? run.fn[0].length : 0;
    const forceSeries = [];
    for (let i = 0; i < fingers; ++i) forceSeries.push({ name: `fn${i + 1}`, values: col(run.fn, i) });
    for (let i = 0; i < fingers; ++i) forceSeries.push({ name: `ft${i + 1}`, values: col(run.ft, i), dashed: true });
    const made = [
      plot(plots, 'object position', run.t, ['x', 'y', 'z'].map((name, k) => ({ name, values: col(run.object, k).map((v) => v * 1000) })), 'mm'),
      plot(plots, 'object roll, pitch, yaw', run.t, ['roll', 'pitch', 'yaw'].map((name, k) => ({ name, values: col(run.object, k + 3).map((v) => (v * 180) / Math.PI) })), 'deg'),
      plot(plots, 'contact forces', run.t, forceSeries, 'N'),
    ];
    let frame = 0;
    function setFrame(k) {
      frame = Math.max(0, Math.min(n - 1, k | 0));
      slider.value = String(frame);
      timeLabel.textContent = `t = ${run.t[frame].toFixed(3)} s (frame ${frame + 1}/${n})`;
      view.pose(run.object[frame], run.hand_frames ? run.hand_frames[frame] : null, run.tips ? run.tips[frame] : null,
                run.mode ? run.mode[frame] : null);
      for (const p of made) {
        const xv = p.x(run.t[frame]).toFixed(1);
        p.cursor.setAttribute('x1', xv);
        p.cursor.setAttribute('x2', xv);
      }
      hook.run.frame = frame;
    }
    let playing = false, startWall = 0, startT = 0;
    function tick(now) {
      if (!playing) return;
      const target = startT + (now - startWall) / 1000;
      let k = frame;
      while (k + 1 < n && run.t[k + 1] <= target) ++k;
      setFrame(k);
      if (k >= n - 1) { playing = false; playButton.textContent = 'play'; return; }
      requestAnimationFrame(tick);
    }
    playButton.addEventListener('click', () => {
      playing = !playing;
      playButton.textContent = playing ? 'pause' : 'play';
      if (playing) {
        if (frame >= n - 1) setFrame(0);
        startWall = performance.now();
        startT = run.t[frame];
        requestAnimationFrame(tick);
      }
    });
    slider.addEventListener('input', () => { playing = false; playButton.textContent = 'play'; setFrame(+slider.value); });
    hook.run = { frames: n, frame: 0, plots: made.length, setFrame };
    setFrame(0);
  }

  // --- compare: the table problems x variants; a click shows that cell's plan ----------------
  function setupCompare(data, panes) {
    const section = document.getElementById('compare');
    section.hidden = false;
    const controls = section.appendChild(el('div', { class: 'controls' }));
    controls.appendChild(el('span', {}, 'value:'));
    const select = controls.appendChild(el('select', { id: 'measure' }));
    for (const m of data.measures) {
      const o = select.appendChild(el('option', { value: m.name }, `${m.name} (${m.primary})`));
      if (m.name === data.default_measure) o.selected = true;
    }
    controls.appendChild(el('span', {}, 'click: show in pane A; shift-click: pane B. Green feasible, ' +
                                        'yellow planned but not feasible, red not planned.'));
    // A long comparison scrolls inside its own box, so the panes stay in view.
    const wrap = section.appendChild(el('div', { class: 'table-wrap' }));
    const table = wrap.appendChild(el('table', { id: 'compare-table' }));
    const byKey = new Map(data.cells.map((c, i) => [`${c.problem}\u0000${c.variant}`, i]));
    const tds = [];
    const selected = { a: null, b: null };
    function selectCell(i, paneName) {
      const cell = data.cells[i];
      if (!cell || cell.plan === null || cell.plan === undefined) return false;
      const pane = paneName === 'b' ? panes[1] : panes[0];
      const plan = data.plans[cell.plan];
      const counts = pane.view.show(plan, false);
      renderPanel(pane.panel, plan);
      pane.view.container.querySelector('.tag').textContent = `${paneName === 'b' ? 'B' : 'A'}: ${cell.problem} / ${cell.variant}`;
      selected[paneName === 'b' ? 'b' : 'a'] = i;
      tds.forEach((td, k) => {
        td.classList.toggle('sel-a', k === selected.a);
        td.classList.toggle('sel-b', k === selected.b);
      });
      hook.views[paneName === 'b' ? 1 : 0] = counts;
      hook.compare.a = selected.a;
      hook.compare.b = selected.b;
      return true;
    }
    function fill() {
      table.innerHTML = '';
      tds.length = 0;
      const head = table.appendChild(el('tr'));
      head.appendChild(el('th', {}, 'problem'));
      for (const v of data.variants) head.appendChild(el('th', {}, v));
      for (const p of data.problems) {
        const tr = table.appendChild(el('tr'));
        tr.appendChild(el('th', {}, p));
        for (const v of data.variants) {
          const i = byKey.get(`${p}\u0000${v}`);
          const cell = i === undefined ? null : data.cells[i];
          const value = cell ? cell.values[select.value] : null;
          const cls = !cell ? '' : cell.feasible ? 'feasible' : cell.planned ? 'planned' : 'failed';
          const td = tr.appendChild(el('td', { class: `cell ${cls}`, title: cell ? [cell.method, cell.reason, cell.note].filter(Boolean).join('; ') : 'not done' },
                                       typeof value === 'number' ? value.toPrecision(4) : '-'));
          if (cell) {
            td.dataset.cell = String(i);
            tds[i] = td;
            td.addEventListener('click', (e) => selectCell(i, e.shiftKey ? 'b' : 'a'));
          }
        }
      }
      tds.forEach((td, k) => {
        if (!td) return;
        td.classList.toggle('sel-a', k === selected.a);
        td.classList.toggle('sel-b', k === selected.b);
      });
    }
    select.addEventListener('change', fill);
    hook.compare = { cells: data.cells.length, plans: data.plans.length, problems: data.problems.length,
                     variants: data.variants.length, a: null, b: null, selectCell };
    fill();
    // Start with the first planned cell in A and the next one of the same problem in B.
    const first = data.cells.findIndex((c) => c.plan !== null);
    if (first >= 0) {
      selectCell(first, 'a');
      const second = data.cells.findIndex((c, k) => k > first && c.plan !== null && c.problem === data.cells[first].problem);
      if (second >= 0) selectCell(second, 'b');
    }
  }

  function main() {
    const data = JSON.parse(document.getElementById('graspkit-view-data').textContent);
    hook.kind = data.kind;
    const panesRoot = document.getElementById('panes');
    const panes = [];
    if (data.kind === 'compare') {
      panes.push(makePane(panesRoot, 'A', true), makePane(panesRoot, 'B', true));
      setupCompare(data.compare, panes);
    } else {
      panes.push(makePane(panesRoot, '', false));
      const plan = data.plans[0];
      hook.views[0] = panes[0].view.show(plan, false);
      renderPanel(panes[0].panel, plan);
      if (data.kind === 'run' && data.run) setupRun(data.run, panes[0].view);
    }
    for (const id of ['opt-transparent', 'opt-hand', 'opt-cones', 'opt-forces', 'opt-labels']) {
      document.getElementById(id).addEventListener('change', () => panes.forEach((p) => p.view.applyOptions()));
    }
    window.addEventListener('resize', () => panes.forEach((p) => p.view.resize()));
    hook.setFrame = hook.run ? hook.run.setFrame : null;
    hook.ready = true;
    console.log('graspkit-view ready ' + JSON.stringify({ kind: hook.kind, views: hook.views, errors: hook.errors,
                                                          frames: hook.run ? hook.run.frames : 0,
                                                          cells: hook.compare ? hook.compare.cells : 0 }));
  }

  try {
    main();
  } catch (e) {
    hook.errors.push(String(e && e.stack ? e.stack : e));
    console.error('graspkit-view failed: ' + e);
  }
})();
