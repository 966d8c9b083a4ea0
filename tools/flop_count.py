#!/usr/bin/env python3
# Flop bits of an elaborated design, per instance, from `verilator --xml-only`:
# every variable written by a non-blocking assignment (an always_ff), its whole
# declared width, per module, summed over the instance tree. The cost figures
# of the front end (docs/front-end.md) come from it, e.g.
#   verilator --xml-only --xml-output vp.xml build/gen/rs_pkg.sv rtl/rs_recip_pkg.sv \
#     rtl/rs_pipe_ctrl.sv rtl/rs_recip.sv rtl/rs_qdiv.sv rtl/rs_qdiv_bank.sv rtl/rs_op_stage.sv \
#     rtl/rs_viewport.sv \
#     --top-module rs_viewport -Wno-fatal
#   tools/flop_count.py vp.xml 1
# (the second argument: how many levels of instances to list).
import sys, re, xml.etree.ElementTree as ET
t = ET.parse(sys.argv[1]).getroot()
types = {}
for d in t.iter():
    if 'id' in d.attrib and d.tag.endswith('dtype'):
        types[d.attrib['id']] = d
def cval(c):
    m = re.match(r"(\d+)'s?h([0-9a-fA-F]+)", c.attrib['name']); return int(m.group(2), 16)
memo = {}
def width(i):
    if i in memo: return memo[i]
    d = types[i]; tag = d.tag; w = 0
    if tag == 'basicdtype':
        l = int(d.attrib.get('left', 0)); r = int(d.attrib.get('right', 0)); w = abs(l - r) + 1
    elif tag in ('refdtype', 'enumdtype', 'memberdtype'):
        w = width(d.attrib['sub_dtype_id'])
    elif tag in ('packarraydtype', 'unpackarraydtype'):
        rg = d.find('range'); cs = rg.findall('const'); n = abs(cval(cs[0]) - cval(cs[1])) + 1
        w = n * width(d.attrib['sub_dtype_id'])
    elif tag in ('structdtype', 'uniondtype'):
        ws = [width(m.attrib['sub_dtype_id']) for m in d.findall('memberdtype')]
        w = sum(ws) if tag == 'structdtype' else max(ws)
    memo[i] = w; return w
mods = {}
for m in t.iter('module'):
    decl = {}; flops = set()
    def walk(e, scope):
        for c in e:
            s = scope
            if c.tag == 'begin' and 'name' in c.attrib: s = scope + (c.attrib['name'],)
            if c.tag == 'var': decl[(scope, c.attrib['name'])] = c.attrib['dtype_id']
            if c.tag == 'assigndly':
                lhs = list(c)[-1]
                v = lhs if lhs.tag == 'varref' else next(lhs.iter('varref'))
                flops.add((s, v.attrib['name']))
            walk(c, s)
    walk(m, ())
    bits = 0
    for (s, n) in flops:
        k = s
        while (k, n) not in decl and k: k = k[:-1]
        bits += width(decl[(k, n)]) if (k, n) in decl else 0
    mods[m.attrib['name']] = bits
def total(cell):
    b = mods.get(cell.attrib['submodname'], 0)
    return b + sum(total(c) for c in cell.findall('cell'))
def show(cell, depth, maxd):
    if depth > maxd: return
    print('  ' * depth + '%s (%s): own %d, total %d' % (cell.attrib['name'], cell.attrib['submodname'],
          mods.get(cell.attrib['submodname'], 0), total(cell)))
    for c in cell.findall('cell'): show(c, depth + 1, maxd)
top = t.find('cells').find('cell')
show(top, 0, int(sys.argv[2]) if len(sys.argv) > 2 else 2)
