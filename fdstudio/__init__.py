"""FD Studio: design, teach and animate closed curves through their Fourier descriptors.

After O. Bertrand, R. Queval and H. Maître, *Shape interpolation using Fourier
descriptors with application to animation graphics*, Signal Processing 3 (1981).
"""

__version__ = "0.1.0"
