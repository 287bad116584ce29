"""ONNX export that OpenCV 4.6's dnn imports.

Measured on this machine (issue 13): torch 1.13's exporter puts Identity nodes on shared
initializers, which OpenCV 4.6 refuses, so each such Identity is replaced by a copy of its
initializer; ReLU6 becomes a 3-input Clip at opset >= 11, also refused, so opset 10. The input
shape is fixed (1 x 3 x H x W).
"""
import onnx
import torch
from onnx import numpy_helper

OPSET = 10


def replace_identities(model):
    graph = model.graph
    initializers = {i.name: i for i in graph.initializer}
    kept, replaced = [], 0
    for node in graph.node:
        if node.op_type == "Identity" and node.input[0] in initializers:
            copy = numpy_helper.from_array(numpy_helper.to_array(initializers[node.input[0]]), node.output[0])
            graph.initializer.append(copy)
            initializers[copy.name] = copy
            replaced += 1
        else:
            kept.append(node)
    # Identities on computed tensors: consumers read the Identity's input instead.
    renames = {}
    final = []
    for node in kept:
        if node.op_type == "Identity":
            renames[node.output[0]] = renames.get(node.input[0], node.input[0])
            replaced += 1
            continue
        final.append(node)
    for node in final:
        for k, name in enumerate(node.input):
            if name in renames:
                node.input[k] = renames[name]
    for out in graph.output:
        if out.name in renames:  # keep the output's name: put back one Identity for it
            final.append(onnx.helper.make_node("Identity", [renames[out.name]], [out.name]))
    del graph.node[:]
    graph.node.extend(final)
    return replaced


def export(model, input_px, path):
    model = model.eval()
    dummy = torch.zeros(1, 3, input_px, input_px)
    torch.onnx.export(model, dummy, path, opset_version=OPSET, input_names=["input"], output_names=["scores"],
                      do_constant_folding=True, dynamic_axes=None)
    m = onnx.load(path)
    replaced = replace_identities(m)
    onnx.checker.check_model(m)
    onnx.save(m, path)
    return replaced
