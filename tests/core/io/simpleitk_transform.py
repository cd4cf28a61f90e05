"""SimpleITK (PyPI) as the independent judge of uscal's ITK transform files.

  simpleitk_transform.py read FILE          prints the 12 numbers of the one affine the file
                                           holds, A row-major then the offset (centre folded
                                           in), one per line, each exactly (repr)
  simpleitk_transform.py composite FILE N*12 writes a CompositeTransform holding that affine
"""
import sys

import SimpleITK as sitk


def the_affine(transform):
    if transform.GetName() == "CompositeTransform":
        composite = sitk.CompositeTransform(transform)
        if composite.GetNumberOfTransforms() != 1:
            raise SystemExit("expected one transform in the composite")
        transform = composite.GetNthTransform(0)
    return sitk.AffineTransform(transform)


def main():
    if sys.argv[1] == "read":
        affine = the_affine(sitk.ReadTransform(sys.argv[2]))
        a = affine.GetMatrix()
        t = affine.GetTranslation()
        c = affine.GetCenter()
        for number in a:
            print(repr(number))
        for row in range(3):
            # ITK: x' = A (x - c) + c + t, so the offset is t + c - A c.
            print(repr(t[row] + c[row] - sum(a[3 * row + k] * c[k] for k in range(3))))
    elif sys.argv[1] == "composite":
        numbers = [float(x) for x in sys.argv[3:15]]
        affine = sitk.AffineTransform(3)
        affine.SetMatrix(numbers[:9])
        affine.SetTranslation(numbers[9:])
        sitk.WriteTransform(sitk.CompositeTransform([affine]), sys.argv[2])
    else:
        raise SystemExit("usage: read FILE | composite FILE 12 numbers")


main()
