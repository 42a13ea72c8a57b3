import numpy as np, math
# parameters from in.wall_drop
Y=5.e6; nu=0.45; e=0.5; mu=0.5
r=0.01*0.5; rho=2500.
dt=1.0e-5; g=9.81
m = 4.0*math.pi/3.0 * r*r*r * rho
Yeff = 1./((1.-nu**2.)/Y+(1.-nu**2.)/Y)
Geff = 1./(2.*(2.-nu)*(1.+nu)/Y+2.*(2.-nu)*(1.+nu)/Y)
lne = math.log(e)
beta = lne/math.sqrt(lne**2.+math.pi**2.)
s56 = 0.91287092917527685576161630466800355658790782499663875
# gravity direction normalisation
zdir=-1.0; length=math.sqrt(zdir*zdir); zacc = g*(zdir/length)
dtf = 0.5*dt*1.0
x=np.array([0.,0.,0.02]); v=np.array([0.,0.,-1.]); w=np.zeros(3)
shear=np.zeros(3)
def force(x,v,w,shearupdate):
    global shear
    f=np.zeros(3); t=np.zeros(3)
    f[2] += m*zacc           # gravity post_force (fix order: gravity before wall)
    # primitive zplane at 0
    pos=x[2]; par=0.0
    delta_w = np.array([0.,0.,par-pos])
    gap = pos-par-r
    if gap <= 0:
        sd = -gap
        d = -delta_w
        rr = r - sd
        rinv = 1.0/rr
        en = d*rinv
        vr = v.copy()
        vn = vr[0]*en[0]+vr[1]*en[1]+vr[2]*en[2]
        vt = vr - vn*en
        deltan = r - rr
        cr = r - 0.5*sd
        wr = cr*w*rinv
        vtr = np.array([vt[0]-(d[2]*wr[1]-d[1]*wr[2]),
                        vt[1]-(d[0]*wr[2]-d[2]*wr[0]),
                        vt[2]-(d[1]*wr[0]-d[0]*wr[1])])
        sqrtval=math.sqrt(r*deltan)
        Sn=2.*Yeff*sqrtval; St=8.*Geff*sqrtval
        kn=4./3.*Yeff*sqrtval; kt=St
        gamman=-2.*s56*beta*math.sqrt(Sn*m)
        gammat=-2.*s56*beta*math.sqrt(St*m)
        Fn = -gamman*vn + kn*deltan
        dF = Fn*en
        if shearupdate:
            shear = shear + vtr*dt
            rsht = shear@en
            shear = shear - rsht*en
        shrmag = math.sqrt(shear@shear)
        Ft = -kt*shear
        if kt*shrmag > mu*abs(Fn):
            if shrmag!=0.0:
                ratio = mu*abs(Fn)/(kt*shrmag); Ft = Ft*ratio
                if shearupdate: shear = -Ft/kt
            else: Ft=np.zeros(3)
        else:
            Ft = Ft - gammat*vtr
        tor = np.cross(en,Ft)
        dF = dF + Ft
        f = f + dF
        t = t - cr*tor
    else:
        shear=np.zeros(3)
    return f,t
f,t = force(x,v,w,False)
out={}
out[0]=(x[2],v[2],f[2])
I=0.4
for n in range(1,8001):
    v = v + dtf/m*f
    x = x + dt*v
    w = w + (dtf/I)/(r*r*m)*t
    f,t = force(x,v,w,True)
    v = v + dtf/m*f
    w = w + (dtf/I)/(r*r*m)*t
    if n%5==0: out[n]=(x[2],v[2],f[2])
# compare
ref={}
L=open('/work/shared/regression/wall_drop/dump.wall_drop.hp').read().split('ITEM: TIMESTEP\n')[1:]
for blk in L:
    ln=blk.split('\n'); step=int(ln[0]); vals=[float(s) for s in ln[8].split()[1:4]]
    ref[step]=vals
def relerr(a,b): return abs(a-b)/max(abs(b),1e-300)
mx=0; worst=None
for s in sorted(ref):
    if 1400<=s<=1560:
        for k in range(3):
            e_=relerr(out[s][k],ref[s][k])
            if e_>mx: mx=e_; worst=(s,k,out[s][k],ref[s][k])
print('first bounce max rel err',mx,worst)
mx=0
for s in sorted(ref):
    for k in range(2):
        e_=relerr(out[s][k],ref[s][k]); mx=max(mx,e_)
print('all steps z,vz max rel err',mx)
for s in [0,5,1400,1405,1450,1500,1555,1560,8000]:
    print(s,out[s],ref[s])
