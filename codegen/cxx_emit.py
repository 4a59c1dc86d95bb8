"""C++ emission of the generated headers (rocket_dims.hpp, rocket_dynamics.hpp, mission_constants.hpp).

Output is deterministic: it depends only on the mission, the model and this generator (no dates,
no absolute paths). Expressions go through sympy.cse and are printed with literal constants as
T(...) so that the float instantiation never promotes to double.
"""

import re

import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.precedence import precedence

import rocket_model as rm

LINE_LIMIT = 100


class ScalarTPrinter(C99CodePrinter):
    """Prints SymPy expressions as C++ over a template scalar type T."""

    def __init__(self, names):
        super().__init__()
        self._names = names  # Symbol -> C++ lvalue text

    def _print_Symbol(self, expr):
        if expr in self._names:
            return self._names[expr]
        return expr.name

    def _print_Integer(self, expr):
        return "T(%d)" % int(expr)

    def _print_Rational(self, expr):
        return "T(%d)/T(%d)" % (expr.p, expr.q)

    def doprint(self, expr, assign_to=None):
        text = super().doprint(expr, assign_to)
        text = re.sub(r"\((T\([^()]*\))\)", r"\1", text)  # (T(0.5)) -> T(0.5)
        return re.sub(r"\s*([*/])\s*", r" \1 ", text)  # clang-format spacing

    def _print_Float(self, expr):
        return "T(%r)" % float(expr)

    def _print_NegativeOne(self, expr):
        return "T(-1)"

    def _print_Zero(self, expr):
        return "T(0)"

    def _print_One(self, expr):
        return "T(1)"

    def _print_Half(self, expr):
        return "T(0.5)"

    def _print_sin(self, expr):
        return "sin(%s)" % self._print(expr.args[0])

    def _print_cos(self, expr):
        return "cos(%s)" % self._print(expr.args[0])

    def _print_Abs(self, expr):
        return "abs(%s)" % self._print(expr.args[0])

    def _print_Pow(self, expr):
        base, exp = expr.args
        b = self.parenthesize(base, precedence(expr))
        if exp.is_Integer:
            n = int(exp)
            if n == 1:
                return b
            if 1 < n <= 4:
                return "(" + "*".join([b] * n) + ")"
            if -4 <= n <= -1:
                return "(T(1)/" + ("(" + "*".join([b] * -n) + "))" if n < -1 else b + ")")
        if exp == sp.Rational(1, 2):
            return "sqrt(%s)" % self._print(base)
        return "pow(%s, %s)" % (self._print(base), self._print(exp))


def _wrap(line, indent):
    """Breaks an over-long assignment at top-level ' + ' / ' - ' / '*' boundaries."""
    if len(line) <= LINE_LIMIT:
        return [line]
    pieces, depth, start = [], 0, 0
    for i, ch in enumerate(line):
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        elif depth == 0 and ch in "+-" and line[i - 1] == " " and line[i + 1] == " ":
            pieces.append(line[start:i].rstrip())
            start = i
    pieces.append(line[start:])
    out, cur = [], pieces[0]
    for piece in pieces[1:]:
        if len(cur) + 1 + len(piece) > LINE_LIMIT:
            out.append(cur)
            cur = " " * (indent + 4) + piece
        else:
            cur = cur + " " + piece
    out.append(cur)
    return out


class Function:
    """One generated inline function template: pointer arguments in, pointer outputs out."""

    def __init__(self, name, doc, inputs, outputs, returns=None):
        self.name = name
        self.returns = returns  # expression returned as T (then outputs is empty)
        self.doc = doc  # list of comment lines
        self.inputs = inputs  # [(c_name, comment, {Symbol: lvalue})]
        self.outputs = outputs  # [(c_name, comment, [(lvalue, expr)])]

    def _reduce(self, extract_calls):
        """CSE of the outputs: (temporaries, [(lvalue, reduced expr)], zero lvalues)."""
        assignments = [a for _, _, lst in self.outputs for a in lst]
        if self.returns is not None:
            assignments = [("return", self.returns)]
        exprs = [sp.sympify(e) for _, e in assignments]
        zero_lvalues = [lv for (lv, _), e in zip(assignments, exprs) if e == 0]
        live = [(lv, e) for (lv, _), e in zip(assignments, exprs) if e != 0]
        # Two CSE phases: first the outputs of the first output array (f, when a function returns
        # f and derivatives) alone, so that f is evaluated by exactly the same operations as in
        # `dynamics` (bitwise equal results); then the rest, reusing the phase-1 temporaries.
        first_name = self.outputs[0][0] if self.outputs else None
        primary = [(lv, e) for lv, e in live if first_name and lv.startswith(first_name + "[")]
        secondary = [(lv, e) for lv, e in live if not (first_name and lv.startswith(first_name + "["))]
        if self.returns is not None:
            primary, secondary = live, []
        temps = sp.numbered_symbols("c")
        rep1, red1 = sp.cse([e for _, e in primary], symbols=temps, order="canonical")
        rep1 = list(rep1)

        def lift_calls(replacements, reduced):
            # Every transcendental call gets a temporary (shared by later phases, hoistable).
            calls = sorted({a for e in reduced for a in e.atoms(sp.sin, sp.cos)}, key=sp.default_sort_key)
            for call in calls:
                sym = next(temps)
                replacements.append((sym, call))
                reduced = [e.xreplace({call: sym}) for e in reduced]
            return reduced

        if secondary or extract_calls:
            red1 = lift_calls(rep1, red1)
        rest = [e for _, e in secondary]
        for sym, sub in rep1:
            rest = [e.subs(sub, sym) for e in rest]
        rep2, red2 = sp.cse(rest, symbols=temps, order="canonical") if rest else ([], [])
        rep2 = list(rep2)
        if extract_calls and red2:
            red2 = lift_calls(rep2, red2)
        return rep1 + rep2, list(zip([lv for lv, _ in primary + secondary], list(red1) + list(red2))), zero_lvalues

    def _body(self, printer, temporaries, outputs, zero_lvalues, used_text):
        body = []
        for sym, expr in temporaries:
            text = printer.doprint(expr)
            used_text.append(text)
            body.extend(_wrap("  const T %s = %s;" % (sym.name, text), 2))
        # Outputs that are entirely zero: clear whole arrays first when that is shorter.
        cleared = set()
        for c_name, _, lst in self.outputs:
            lvs = [lv for lv, _ in lst]
            zeros = [lv for lv in lvs if lv in zero_lvalues]
            if len(zeros) > 8:
                body.append("  for (int i = 0; i < %d; ++i) {" % len(lvs))
                body.append("    %s[i] = T(0);" % c_name)
                body.append("  }")
                cleared.update(zeros)
        for lv in zero_lvalues:
            if lv not in cleared:
                body.append("  %s = T(0);" % lv)
        for lv, expr in outputs:
            text = printer.doprint(expr)
            used_text.append(text)
            if lv == "return":
                body.extend(_wrap("  return %s;" % text, 2))
            else:
                body.extend(_wrap("  %s = %s;" % (lv, text), 2))
        return body

    @staticmethod
    def _head(doc, ret, name, args):
        head = ["// " + line if line else "//" for line in doc]
        head.append("template <typename T>")
        sig = "inline %s %s(%s) {" % (ret, name, ", ".join(args))
        if len(sig) > LINE_LIMIT:
            head.append("inline %s %s(" % (ret, name))
            for i, a in enumerate(args):
                head.append("    %s%s" % (a, "," if i + 1 < len(args) else ") {"))
        else:
            head.append(sig)
        return head

    @staticmethod
    def _preamble(inputs, used_text):
        pre = []
        joined = "\n".join(used_text)
        for fn in ("abs", "cos", "pow", "sin", "sqrt"):
            if fn + "(" in joined:
                # sin and cos: the firmware's own (firmware/common/trig.hpp), the same bits on every target
                space = "::rocket::math" if fn in ("sin", "cos") else "std"
                pre.append("  using %s::%s;" % (space, fn))
        for n in inputs:
            if not any(n + "[" in t for t in used_text):
                pre.append("  static_cast<void>(%s);  // structurally unused" % n)
        return pre

    def _names(self):
        names = {}
        for _, _, mapping in self.inputs:
            names.update(mapping)
        return names

    def render(self):
        temporaries, outputs, zero_lvalues = self._reduce(extract_calls=False)
        used_text = []
        body = self._body(ScalarTPrinter(self._names()), temporaries, outputs, zero_lvalues, used_text)
        args = ["const T* %s" % n for n, _, _ in self.inputs] + ["T* %s" % n for n, _, _ in self.outputs]
        ret = "T" if self.returns is not None else "void"
        head = self._head(self.doc, ret, self.name, args)
        pre = self._preamble([n for n, _, _ in self.inputs], used_text)
        return "\n".join(head + pre + body + ["}"]) + "\n"

    def render_held(self, held_symbols, count_name):
        """The same function split for an input held over many calls (an integrator interval):

        <name>_held_terms(u, p, w) computes every subexpression that depends only on u and p
        (trigonometric functions of the nozzle angle, divisions by the parameters) once;
        <name>_held(..., w, ...) evaluates the rest. Same operations, so bitwise the same results.
        """
        temporaries, outputs, zero_lvalues = self._reduce(extract_calls=True)
        invariant, variant, inv_syms = [], [], set()
        for sym, expr in temporaries:
            if expr.free_symbols <= set(held_symbols) | inv_syms:
                inv_syms.add(sym)
                invariant.append((sym, expr))
            else:
                variant.append((sym, expr))
        w_names = {sym: "w[%d]" % k for k, (sym, _) in enumerate(invariant)}
        names = self._names()
        names.update(w_names)

        # The terms function: inputs u and p only.
        term_inputs = [(n, c, m) for n, c, m in self.inputs if set(m) & set(held_symbols)]
        term_printer = ScalarTPrinter(names)
        used_terms = []
        term_body = []
        for sym, expr in invariant:
            text = term_printer.doprint(expr)
            used_terms.append(text)
            term_body.extend(_wrap("  %s = %s;" % (w_names[sym], text), 2))
        term_args = ["const T* %s" % n for n, _, _ in term_inputs] + ["T* w"]
        term_doc = [
            "Held-input terms of %s (they depend only on u and p):" % self.name,
            "writes w[%s], once per interval of constant input." % count_name,
        ]
        out = self._head(term_doc, "void", self.name + "_held_terms", term_args)
        out += self._preamble([n for n, _, _ in term_inputs], used_terms) + term_body + ["}", ""]

        used_text = [w for w in w_names.values()]
        body = self._body(ScalarTPrinter(names), variant, outputs, zero_lvalues, used_text)
        inputs = [n for n, _, _ in self.inputs]
        args = ["const T* %s" % n for n in inputs[:3]] + ["const T* w"]
        args += ["const T* %s" % n for n in inputs[3:]] + ["T* %s" % n for n, _, _ in self.outputs]
        doc = ["%s, given w from" % self.name, "%s_held_terms(u, p, w) for this u and p." % self.name]
        out += self._head(doc, "void", self.name + "_held", args)
        out += self._preamble(inputs, used_text) + body + ["}"]
        header = "// Number of held-input terms of %s_held.\ninline constexpr int %s = %d;\n\n" % (
            self.name,
            count_name,
            len(invariant),
        )
        return header + "\n".join(out) + "\n"


def align_trailing_comments(text):
    """Aligns the trailing `//` comments of consecutive code lines, as clang-format does."""
    lines = text.split("\n")
    out, run = [], []

    def flush():
        if run:
            width = max(len(code) for code, _ in run)
            out.extend("%s  // %s" % (code.ljust(width), comment) for code, comment in run)
            run.clear()

    for line in lines:
        code, sep, comment = line.partition("  // ")
        if sep and code.strip() and not code.lstrip().startswith("//"):
            run.append((code.rstrip(), comment))
        else:
            flush()
            out.append(line)
    flush()
    return "\n".join(out)


def _vector_names(prefix, symbols):
    return {sym: "%s[%d]" % (prefix, i) for i, sym in enumerate(symbols)}


def _colmajor(prefix, matrix):
    rows, cols = matrix.shape
    return [("%s[%d]" % (prefix, j * rows + i), matrix[i, j]) for j in range(cols) for i in range(rows)]


def _index_comment():
    return [
        "s[%d] %s [%s]" % (i, n, u)
        for i, (n, u) in enumerate(zip(rm.STATE_NAMES, rm.STATE_UNITS))
    ]


def header_lines(filename, source_label, input_hash, what):
    return [
        "// %s: %s" % (filename, what),
        "// Generated from %s by codegen/generate.py. DO NOT EDIT." % source_label,
        "// To change it, edit the mission file or codegen/*.py and run",
        "// `cmake --build <build> --target regenerate` (docs/adding-a-vehicle.md).",
        "// inputs-sha256: %s" % input_hash,
        "// (SHA-256 over the mission file bytes and the generator sources codegen/*.py)",
        "#pragma once",
        "",
    ]


def emit_dims(mission, source_label, input_hash):
    out = header_lines(
        "rocket_dims.hpp", source_label, input_hash, "compile-time sizes and index names"
    )
    out += [
        "namespace rocket::gen {",
        "",
        "// Sizes of the continuous model sdot = f(s, u; p).",
        "struct ModelDims {",
        "  static constexpr int nx = %d;  // states s = [x, y, alpha, vx, vy, alpha_rate]" % rm.NX,
        "  static constexpr int nu = %d;  // inputs u = [thrust, nozzle]" % rm.NU,
        "  static constexpr int np = %d;  // runtime model parameters p = [mass, length, gravity, d]" % rm.NP,
        "  static constexpr int nz = %d;  // z = [s; u], the variables of the Hessians" % rm.NZ,
        "};",
        "",
    ]

    def enum(name, what, members, names, units):
        lines = ["// Index into %s." % what, "enum %s : int {" % name]
        items = ["%s = %d," % (m, i) for i, m in enumerate(members)]
        width = max(len(t) for t in items)
        for item, n, u in zip(items, names, units):
            lines.append("  %s  // %s [%s]" % (item.ljust(width), n, u))
        return lines + ["};", ""]

    out += enum("StateIndex", "the state s", rm.STATE_ENUM, rm.STATE_NAMES, rm.STATE_UNITS)
    out += enum("InputIndex", "the input u", rm.INPUT_ENUM, rm.INPUT_NAMES, rm.INPUT_UNITS)
    out += enum("ParamIndex", "the model parameters p", rm.PARAM_ENUM, rm.PARAM_NAMES, rm.PARAM_UNITS)
    for name in sorted(mission["formulation"], key=lambda n: ("paper", "landing").index(n)):
        form = mission["formulation"][name]
        out += [
            "// Compile-time sizes of the '%s' formulation." % name,
            "struct %sFormulationDims {" % name.capitalize(),
            "  static constexpr int horizon = %d;  // N shooting intervals" % form["horizon"],
            "  static constexpr int substeps = %d;  // M RK4 substeps per interval" % form["substeps"],
            "};",
            "",
        ]
    out += [
        "// SHA-256 of the generator inputs (mission file bytes + codegen/*.py).",
        "inline constexpr char kInputHash[] =",
        '    "%s";' % input_hash,
        "",
        "}  // namespace rocket::gen",
    ]
    return align_trailing_comments("\n".join(out) + "\n")


def _lit(value):
    text = repr(float(value))
    return text


def emit_constants(mission, source_label, input_hash):
    v, t, pl = mission["vehicle"], mission["touchdown"], mission["plant"]
    out = header_lines(
        "mission_constants.hpp",
        source_label,
        input_hash,
        "constexpr defaults of every mission key (SI units, radians)",
    )
    out += [
        "namespace rocket::gen {",
        "",
        "// What the controller's model assumes (runtime parameters; these are the defaults).",
        "struct VehicleDefaults {",
        "  double mass;        // [kg]",
        "  double length;      // [m] nozzle at length/2 below the centre of mass",
        "  double width;       // [m] base width (the base corners are the contact points)",
        "  double gravity;     // [m/s^2]",
        "  double thrust_min;  // [N]",
        "  double thrust_max;  // [N]",
        "  double nozzle_max;  // [rad] symmetric nozzle deflection limit",
        "};",
        "",
        "// Touchdown tolerances that make an outcome 'landed'.",
        "struct TouchdownDefaults {",
        "  double x_err;       // [m] |x - target x|",
        "  double vx;          // [m/s] |vx|",
        "  double vy;          // [m/s] |vy|",
        "  double alpha;       // [rad] |alpha|",
        "  double alpha_rate;  // [rad/s] |alpha_rate|",
        "  double t_max;       // [s] touchdown must happen by then",
        "};",
        "",
        "// The simulated truth (defaults equal the vehicle).",
        "struct PlantDefaults {",
        "  double mass;    // [kg]",
        "  double length;  // [m]",
        "};",
        "",
        "// Runtime defaults of one MPC formulation (the sizes are in rocket_dims.hpp).",
        "// An absent optional key means: constraint disabled, y_ref = 0, soft weights 1e3.",
        "struct FormulationDefaults {",
        "  double interval;  // [s] h, length of one shooting interval",
        "  double Q[6];      // stage state weights (diagonal)",
        "  double R[2];      // stage input weights (diagonal)",
        "  double Qf[6];     // terminal state weights (diagonal)",
        "  double Rf[2];     // terminal input weights (diagonal)",
        "  double y_ref;     // [m] height reference",
        "  bool ground_floor_enabled;",
        "  double ground_floor;  // [m] soft bound y >= ground_floor",
        "  bool alpha_bound_enabled;",
        "  double alpha_max;  // [rad] soft bound |alpha| <= alpha_max",
        "  bool sink_rate_enabled;",
        "  double sink_rate_gain;  // [1/s] soft bound vy >= -(sink_rate_gain * y + sink_rate_min)",
        "  double sink_rate_min;   // [m/s]",
        "  double glide_slope;   // [-] soft cone |x - x_pad| <= glide_slope * y + glide_offset, if > 0",
        "  double glide_offset;  // [m]",
        "  double lateral_speed_gain;  // [1/s] soft rows |vx| <= lateral_speed_gain * y + lateral_speed_min, if > 0",
        "  double lateral_speed_min;   // [m/s]",
        "  double lateral_speed_onset;  // [s] the lateral-speed rows act at the nodes with k h >= onset (and k >= 1)",
        "  double braking_gain;  // [1/s] soft row vy >= -(braking_gain * y + braking_min), if > 0",
        "  double braking_min;   // [m/s]",
        "  double braking_upper_gain;  // [1/s] soft row vy >= -(braking_upper_gain * y + braking_upper_min), if > 0",
        "  double braking_upper_min;   // [m/s]",
        "  double braking_soft_l1;  // L1 penalty on the braking row's slack",
        "  double braking_soft_l2;  // L2 penalty on the braking row's slack",
        "  double soft_l1;  // L1 penalty on constraint slacks",
        "  double soft_l2;  // L2 penalty on constraint slacks",
        "  double thrust_floor;  // [N] lower thrust bound of the plan (the vehicle's thrust_min if larger)",
        "  double input_rate_weight[2];  // [1/(N/s)^2, 1/(rad/s)^2] weights of |(u_k - u_{k-1}) / h|^2",
        "  double fuel_weight;  // [1/(N s)] weight of the thrust impulse h F_k",
        "};",
        "",
        'inline constexpr char kMissionName[] = "%s";' % mission["name"],
        "",
        "inline constexpr VehicleDefaults kVehicle{",
    ]
    for key in ("mass", "length", "width", "gravity", "thrust_min", "thrust_max", "nozzle_max"):
        out.append("    %s,  // %s" % (_lit(v[key]), key))
    out += ["};", ""]
    state = mission["initial"]["state"]
    out.append("// [x, y, alpha, vx, vy, alpha_rate] initial state")
    out.append(
        "inline constexpr double kInitialState[6] = {%s};" % ", ".join(_lit(x) for x in state)
    )
    out += [
        "",
        "// [m] pad position; the target state is [target_x, 0, 0, 0, 0, 0]",
        "inline constexpr double kTargetX = %s;" % _lit(mission["target"]["x"]),
        "",
        "inline constexpr TouchdownDefaults kTouchdown{",
    ]
    for key in ("x_err", "vx", "vy", "alpha", "alpha_rate", "t_max"):
        out.append("    %s,  // %s" % (_lit(t[key]), key))
    out += ["};", "", "inline constexpr PlantDefaults kPlant{"]
    for key in ("mass", "length"):
        out.append("    %s,  // %s" % (_lit(pl[key]), key))
    out += ["};", ""]

    def arr(values):
        return "{" + ", ".join(_lit(x) for x in values) + "}"

    def boolean(flag):
        return "true" if flag else "false"

    for name in ("paper", "landing"):
        f = mission["formulation"][name]
        out += [
            "inline constexpr FormulationDefaults k%sFormulation{" % name.capitalize(),
            "    %s,  // interval" % _lit(f["interval"]),
            "    %s,  // Q" % arr(f["Q"]),
            "    %s,  // R" % arr(f["R"]),
            "    %s,  // Qf" % arr(f["Qf"]),
            "    %s,  // Rf" % arr(f["Rf"]),
            "    %s,  // y_ref" % _lit(f["y_ref"]),
            "    %s,  // ground_floor_enabled" % boolean(f["ground_floor_enabled"]),
            "    %s,  // ground_floor" % _lit(f["ground_floor"]),
            "    %s,  // alpha_bound_enabled" % boolean(f["alpha_bound_enabled"]),
            "    %s,  // alpha_max" % _lit(f["alpha_max"]),
            "    %s,  // sink_rate_enabled" % boolean(f["sink_rate_enabled"]),
            "    %s,  // sink_rate_gain" % _lit(f["sink_rate_gain"]),
            "    %s,  // sink_rate_min" % _lit(f["sink_rate_min"]),
            "    %s,  // glide_slope" % _lit(f["glide_slope"]),
            "    %s,  // glide_offset" % _lit(f["glide_offset"]),
            "    %s,  // lateral_speed_gain" % _lit(f["lateral_speed_gain"]),
            "    %s,  // lateral_speed_min" % _lit(f["lateral_speed_min"]),
            "    %s,  // lateral_speed_onset" % _lit(f["lateral_speed_onset"]),
            "    %s,  // braking_gain" % _lit(f["braking_gain"]),
            "    %s,  // braking_min" % _lit(f["braking_min"]),
            "    %s,  // braking_upper_gain" % _lit(f["braking_upper_gain"]),
            "    %s,  // braking_upper_min" % _lit(f["braking_upper_min"]),
            "    %s,  // braking_soft_l1" % _lit(f["braking_soft_l1"]),
            "    %s,  // braking_soft_l2" % _lit(f["braking_soft_l2"]),
            "    %s,  // soft_l1" % _lit(f["soft_l1"]),
            "    %s,  // soft_l2" % _lit(f["soft_l2"]),
            "    %s,  // thrust_floor" % _lit(f["thrust_floor"]),
            "    %s,  // input_rate_weight" % arr(f["input_rate_weight"]),
            "    %s,  // fuel_weight" % _lit(f["fuel_weight"]),
            "};",
            "",
        ]
    out.append("}  // namespace rocket::gen")
    return align_trailing_comments("\n".join(out) + "\n")


def emit_dynamics(source_label, input_hash):
    model = rm.RocketModel()
    s_in = ("s", "[%d] state, see StateIndex" % rm.NX, _vector_names("s", model.s))
    u_in = ("u", "[%d] input, see InputIndex" % rm.NU, _vector_names("u", model.u))
    p_in = ("p", "[%d] parameters, see ParamIndex" % rm.NP, _vector_names("p", model.p))
    a_mat, b_mat = model.jacobians()
    lam, hess = model.lagrangian_hessian()
    sens, dsens = model.forward_sensitivity()
    l_in = ("lambda", "[%d] multipliers of f" % rm.NX, _vector_names("lambda", lam))
    s_names = {sens[i, j]: "S[%d]" % (j * rm.NX + i) for j in range(rm.NZ) for i in range(rm.NX)}
    sens_in = ("S", "6 x 8", s_names)

    functions = [
        Function(
            "nozzle_arm",
            ["r(p) [m]: distance of the nozzle below the centre of mass, r = L/2."],
            [p_in],
            [],
            returns=model.arm,
        ),
        Function(
            "moment_of_inertia",
            ["I(p) [kg m^2]: moment of inertia about the centre of mass, I = m L^2 / 12."],
            [p_in],
            [],
            returns=model.inertia,
        ),
        Function(
            "dynamics",
            [
                "Continuous dynamics f = sdot(s, u; p).",
                "s[6] state, u[2] input, p[%d] parameters -> f[6] [m/s, m/s, rad/s, m/s^2, m/s^2, rad/s^2]." % rm.NP,
            ],
            [s_in, u_in, p_in],
            [("f", "", [("f[%d]" % i, model.f[i]) for i in range(rm.NX)])],
        ),
        Function(
            "dynamics_jacobian",
            [
                "f (as in dynamics) and its Jacobians A = df/ds (6 x 6) and B = df/du (6 x 2),",
                "column-major: A[j * 6 + i] = df_i / ds_j, B[j * 6 + i] = df_i / du_j.",
            ],
            [s_in, u_in, p_in],
            [
                ("f", "", [("f[%d]" % i, model.f[i]) for i in range(rm.NX)]),
                ("A", "", _colmajor("A", a_mat)),
                ("B", "", _colmajor("B", b_mat)),
            ],
        ),
        Function(
            "dynamics_parameter_jacobian",
            [
                "P = df/dp (6 x %d, column-major: P[j * 6 + i] = df_i / dp_j), the derivative the" % rm.NP,
                "navigation filter needs for the mass and the disturbance accelerations.",
            ],
            [s_in, u_in, p_in],
            [("P", "", _colmajor("P", model.parameter_jacobian()))],
        ),
        Function(
            "dynamics_hessian",
            [
                "H = d^2(lambda^T f) / dz^2 (8 x 8, symmetric, column-major), z = [s; u].",
                "lambda[6] weights of the components of f.",
            ],
            [s_in, u_in, p_in, l_in],
            [("H", "", _colmajor("H", hess))],
        ),
        Function(
            "dynamics_forward_sensitivity",
            [
                "Forward sensitivity product for integrators with the input held over the interval:",
                "given S = ds/dz (6 x 8, column-major; z = [s0; u], the integrator's variables) at",
                "the evaluation point s, writes f (as in dynamics) and dS = A S + B [0 I] (6 x 8,",
                "column-major), i.e. d f(s(z), u) / dz. Structural zeros of A and B are skipped.",
                "dS must not alias S.",
            ],
            [s_in, u_in, p_in, sens_in],
            [
                ("f", "", [("f[%d]" % i, model.f[i]) for i in range(rm.NX)]),
                ("dS", "", _colmajor("dS", dsens)),
            ],
        ),
    ]

    out = header_lines(
        "rocket_dynamics.hpp",
        source_label,
        input_hash,
        "continuous dynamics and derivatives from codegen/rocket_model.py",
    )
    out += [
        "// Raw-array templates over the scalar type T (float, double); all matrices column-major.",
        "// s = [x, y, alpha, vx, vy, alpha_rate] [m, m, rad, m/s, m/s, rad/s], world x right, y up,",
        "// alpha positive clockwise from vertical; u = [thrust F [N], nozzle theta [rad], positive",
        "// clockwise]; p = [mass [kg], length [m], gravity [m/s^2], disturbance d = [d_x, d_y,",
        "// d_alpha] [m/s^2, m/s^2, rad/s^2]].",
        "//   x''     =  F/m sin(alpha + theta) + d_x",
        "//   y''     =  F/m cos(alpha + theta) - g + d_y",
        "//   alpha'' = -(r/I) F sin(theta) + d_alpha,  r = L/2, I = m L^2 / 12",
        "",
        "#include <cmath>",
        "",
        '#include "firmware/common/trig.hpp"',
        "",
        "namespace rocket::gen {",
        "",
    ]
    held = list(model.u) + list(model.p)
    for fn in functions:
        out.append(fn.render())
    out += [
        "// Held-input variants for integrators: the input u is constant over an interval, so",
        "// everything that depends only on (u, p) is computed once by *_held_terms.",
        "",
    ]
    for fn in functions:
        if fn.name == "dynamics":
            out.append(fn.render_held(held, "kDynamicsHeldTerms"))
        elif fn.name == "dynamics_forward_sensitivity":
            out.append(fn.render_held(held, "kForwardSensitivityHeldTerms"))
    out.append("}  // namespace rocket::gen")
    return "\n".join(out) + "\n"
